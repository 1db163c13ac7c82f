// SPDX-License-Identifier: MIT
#include "models/energy.hpp"

#include <algorithm>
#include <cmath>

namespace davn::models {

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

} // namespace davn::models
