// SPDX-License-Identifier: MIT
#include "models/delay.hpp"

namespace davn::models {

double request_delay_s(double d_m, double rate_bps, double request_bits, double sojourn_s,
                       double response_bits, double c) noexcept {
    return (d_m / c + request_bits / rate_bps) + sojourn_s + (d_m / c + response_bits / rate_bps);
}

VehicleDelay vehicle_delay(double d_m, double rate_bps, const Sojourn& s, const Params& p) noexcept {
    const auto& q = p.queue;
    const double c = p.channel.speed_of_light_mps;
    const double response = 8.0 * p.channel.message_size_bytes;
    VehicleDelay v;
    v.w1_s = request_delay_s(d_m, rate_bps, 8.0 * q.safety_size_bytes, s.s1_s, response, c);
    v.w2_s = request_delay_s(d_m, rate_bps, 8.0 * q.state_size_bytes, s.s2_s, response, c);
    const double l1 = q.safety_rate_per_vehicle_hz, l2 = q.state_rate_per_vehicle_hz;
    // A class without arrivals has no weight (keeps 0 * inf out of the mean).
    const double a1 = l1 > 0.0 ? l1 * v.w1_s : 0.0, a2 = l2 > 0.0 ? l2 * v.w2_s : 0.0;
    v.mean_s = (a1 + a2) / (l1 + l2);
    const double T = p.delay.deadline_s;
    v.miss = (l1 * (v.w1_s > T ? 1.0 : 0.0) + l2 * (v.w2_s > T ? 1.0 : 0.0)) / (l1 + l2);
    return v;
}

} // namespace davn::models
