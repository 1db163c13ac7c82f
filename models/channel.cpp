// SPDX-License-Identifier: MIT
#include "models/channel.hpp"

namespace davn::models {

ChannelConstants channel_constants(const Params& p) {
    const auto& c = p.channel;
    ChannelConstants k;
    k.los_a = c.los_a;
    k.los_b = c.los_b;
    k.eta_nlos_db = c.eta_nlos_db;
    k.eta_diff_db = c.eta_los_db - c.eta_nlos_db;
    const double wave = c.speed_of_light_mps / (4.0 * std::numbers::pi * c.carrier_frequency_hz);
    k.rx_k = p.uav.tx_power_w * wave * wave;
    k.d2d_rx_k = k.rx_k * std::pow(10.0, -c.eta_d2d_db / 10.0);
    k.noise_w = noise_power_w(c);
    k.interference = c.interference == Interference::all;
    k.bandwidth_hz = c.bandwidth_hz;
    k.tx_power_w = p.uav.tx_power_w;
    k.inv_c = 1.0 / c.speed_of_light_mps;
    return k;
}

} // namespace davn::models
