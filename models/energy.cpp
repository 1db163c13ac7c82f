// SPDX-License-Identifier: MIT
#include "models/energy.hpp"

#include "models/channel.hpp"

#include <algorithm>
#include <cmath>

namespace davn::models {

double message_energy_j(double bits, double rate_bps, double tx_power_w) noexcept {
    return bits / rate_bps * tx_power_w;
}

double propulsion_power_w(double v, const EnergyParams& e) noexcept {
    const double v2 = v * v;
    const double v0_2 = e.induced_velocity_mps * e.induced_velocity_mps;
    const double blade = e.p0_w * (1.0 + 3.0 * v2 / (e.tip_speed_mps * e.tip_speed_mps));
    const double induced =
        e.p1_w * std::sqrt(std::sqrt(1.0 + v2 * v2 / (4.0 * v0_2 * v0_2)) - v2 / (2.0 * v0_2));
    const double parasite =
        0.5 * e.fuselage_drag_ratio * e.air_density_kg_m3 * e.rotor_solidity * e.rotor_disc_area_m2 * v2 * v;
    return blade + induced + parasite;
}

double move_energy_j(double v_mps, double z_prev_m, double z_m, double step_s,
                     const EnergyParams& e, double weight_n) noexcept {
    return propulsion_power_w(v_mps, e) * step_s + weight_n * std::max(z_m - z_prev_m, 0.0);
}

void d2d_energy_sums(std::span<const double> x, std::span<const double> y,
                     std::span<const double> z, const Params& p, std::span<double> out) {
    const double bits = 8.0 * p.channel.message_size_bytes;
    for (std::size_t i = 0; i < x.size(); ++i) {
        double sum = 0.0;
        for (std::size_t m = 0; m < x.size(); ++m)
            if (m != i) sum += message_energy_j(bits, d2d_rate_bps(x, y, z, i, m, p), p.uav.tx_power_w);
        out[i] = sum;
    }
}

EnergyTerms energy_terms(std::span<const double> d2v, double d2d_sum_j, double move_j) noexcept {
    EnergyTerms t;
    for (double e : d2v) t.d2v_sum_j += e;
    t.d2v_mean_j = d2v.empty() ? 0.0 : t.d2v_sum_j / static_cast<double>(d2v.size());
    t.d2d_sum_j = d2d_sum_j;
    t.move_j = move_j;
    t.mean_energy_j = t.d2v_mean_j + t.d2d_sum_j + t.move_j;
    return t;
}

} // namespace davn::models
