// SPDX-License-Identifier: MIT
#pragma once

// Air-to-ground (D2V) and air-to-air (D2D) links, report §2.1, D9-D15.
// Scalar reference forms; models/step.hpp evaluates the same equations over
// whole steps. Distances in m, angles in degrees, powers in W, rates bit/s.

#include "models/params.hpp"

#include <cstddef>
#include <span>

namespace davn::models {

// D9: elevation angle atan2(z, d_hor) in degrees; 90 straight below the UAV.
double elevation_deg(double z_m, double d_hor_m) noexcept;

// D9: P_LoS = 1 / (1 + a exp(-b (theta - a))), theta in degrees.
double los_probability(double theta_deg, const ChannelParams& c) noexcept;

// D10: free-space path loss 20 log10(4 pi f_c d / c) in dB.
double fspl_db(double d_m, const ChannelParams& c) noexcept;

// D10: mean D2V path loss in dB, FSPL(d_euc) + P_LoS eta_LoS + (1 - P_LoS) eta_NLoS,
// for a vehicle at horizontal distance d_hor from a UAV at height z.
double mean_path_loss_db(double z_m, double d_hor_m, const ChannelParams& c) noexcept;

// D11: linear gain of a loss in dB, 10^(-loss/10).
double gain_from_db(double loss_db) noexcept;

// D11 without logarithms: G = (c / (4 pi f_c d))^2 * 10^(-(eta_N + P_LoS (eta_L - eta_N)) / 10).
double d2v_gain(double z_m, double d_hor_m, const ChannelParams& c) noexcept;

// D12: noise power N0 * B in W (-174 dBm/Hz over 100 MHz = -94 dBm).
double noise_power_w(const ChannelParams& c) noexcept;
double dbm_to_w(double dbm) noexcept;

// D13: SINR of a received power over interference plus noise (all in W).
double sinr(double signal_w, double interference_w, double noise_w) noexcept;

// D13: SINR at a receiver of UAV `from`, given the power received from every
// UAV (rx_w[n] = p G_nj). Interference::all sums the other UAVs in index
// order, skipping `also_skip` as well (D15 uses it for the receiving UAV).
double sinr_of(std::span<const double> rx_w, std::size_t from, Interference model,
               double noise_w, std::size_t also_skip = static_cast<std::size_t>(-1)) noexcept;

// D13: Shannon rate B log2(1 + SINR) in bit/s.
double shannon_rate_bps(double sinr, double bandwidth_hz) noexcept;

// D15: D2D gain between two UAVs at 3-D distance d: 10^(-(FSPL(d) + eta_D2D)/10).
double d2d_gain(double d_m, const ChannelParams& c) noexcept;

// D15: 3-D distance between UAVs a and b.
double uav_distance_m(std::span<const double> x, std::span<const double> y,
                      std::span<const double> z, std::size_t a, std::size_t b) noexcept;

// D15: rate of the D2D link i -> m (UAVs other than i and m interfere under
// Interference::all). Positions in m, one entry per UAV.
double d2d_rate_bps(std::span<const double> x, std::span<const double> y,
                    std::span<const double> z, std::size_t i, std::size_t m,
                    const Params& p) noexcept;

} // namespace davn::models
