// SPDX-License-Identifier: MIT
#pragma once

// UAV energy, report §2 (eq. energyconsumption), §2.2, D14-D18. Energies in
// J, powers in W, speeds in m/s.

#include "models/params.hpp"

#include <span>

namespace davn::models {

// D14/D15: energy to send `bits` at `rate_bps` with transmit power p: (bits / C) p.
double message_energy_j(double bits, double rate_bps, double tx_power_w) noexcept;

// D16: rotary-wing propulsion power P(V) for level flight at speed V
// (Zeng, Xu, Zhang 2019, eq. 12). P(0) = p0 + p1.
double propulsion_power_w(double v_mps, const EnergyParams& e) noexcept;

// D17: energy of one step of length step_s flown at horizontal speed v from
// height z_prev to z: P(v) step_s + weight max(z - z_prev, 0).
double move_energy_j(double v_mps, double z_prev_m, double z_m, double step_s,
                     const EnergyParams& e, double weight_n) noexcept;

// D15: sum over m != i of E_D2D_im, for every UAV i (positions in m, one
// entry per UAV; out has one entry per UAV).
void d2d_energy_sums(std::span<const double> x, std::span<const double> y,
                     std::span<const double> z, const Params& p, std::span<double> out);

// D18: the per-UAV energy observation and its three terms.
struct EnergyTerms {
    double d2v_mean_j = 0; // mean over served vehicles of E_D2V (0 when none)
    double d2v_sum_j = 0;  // sum over served vehicles of E_D2V
    double d2d_sum_j = 0;  // sum over the other UAVs of E_D2D
    double move_j = 0;     // E_move for this step
    double mean_energy_j = 0; // d2v_mean + d2d_sum + move
};
EnergyTerms energy_terms(std::span<const double> d2v_energy_served_j, double d2d_sum_j,
                         double move_j) noexcept;

} // namespace davn::models
