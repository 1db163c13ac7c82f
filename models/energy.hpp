// SPDX-License-Identifier: MIT
#pragma once

// UAV energy, report §2 (eq. energyconsumption), §2.2, D14-D18. Energies in
// J, powers in W, speeds in m/s. Message energy is defined for one link
// (double) and for the step kernel's blocks (see models/channel.hpp).

#include "models/params.hpp"

#include <cstdint>

namespace davn::models {

// D14, D15: energy to send for tx_s seconds with transmit power p, (8 S / C) p.
template <class T> T message_energy_j(const T& tx_s, double tx_power_w) { return tx_s * tx_power_w; }

// D16: rotary-wing propulsion power P(V) for level flight at speed V
// (Zeng, Xu, Zhang 2019, eq. 12). P(0) = p0 + p1.
double propulsion_power_w(double v_mps, const EnergyParams& e) noexcept;

// D17: energy of one step of length step_s flown at horizontal speed v from
// height z_prev to z: P(v) step_s + weight max(z - z_prev, 0).
double move_energy_j(double v_mps, double z_prev_m, double z_m, double step_s,
                     const EnergyParams& e, double weight_n) noexcept;

// D18: the mean D2V message energy over the served vehicles from their sum,
// 0 when none is served (not NaN: the observation is a sum of terms).
inline double d2v_energy_mean_j(double d2v_sum_j, std::uint32_t served) noexcept {
    return served > 0 ? d2v_sum_j / static_cast<double>(served) : 0.0;
}

// D18: the energy observation, mean D2V + D2D sum + move.
inline double mean_energy_j(double d2v_mean_j, double d2d_sum_j, double move_j) noexcept {
    return d2v_mean_j + d2d_sum_j + move_j;
}

} // namespace davn::models
