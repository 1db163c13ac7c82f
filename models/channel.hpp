// SPDX-License-Identifier: MIT
#pragma once

// Air-to-ground (D2V) and air-to-air (D2D) links, report §2.1, D9-D15.
//
// Each equation is defined once, here, as a function of a value type T:
// double for one link (the model tests check these against hand
// calculations), or the step kernel's block of links (models/step.cpp),
// which supplies Ops<T> for its blocks. Distances in m, angles in degrees,
// powers in W, rates in bit/s.

#include "models/params.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace davn::models {

// The elementwise functions the equations use. Ops<double> is the C
// library's; the kernel's blocks have their own (same functions, evaluated
// on whole blocks).
template <class T> struct Ops;
template <> struct Ops<double> {
    static double exp(double x) noexcept { return std::exp(x); }
    static double log2(double x) noexcept { return std::log2(x); }
    // atan2(y, x) in degrees.
    static double atan2_deg(double y, double x) noexcept { return std::atan2(y, x) * (180.0 / std::numbers::pi); }
    // 1 where x > limit, else 0.
    static double above(double x, double limit) noexcept { return x > limit ? 1.0 : 0.0; }
};

// The channel's constants in SI, multiplied out once per evaluation: what
// the equations below take.
struct ChannelConstants {
    double los_a = 0, los_b = 0;          // D9
    double eta_nlos_db = 0;               // D10: eta_NLoS
    double eta_diff_db = 0;               // D10: eta_LoS - eta_NLoS
    double rx_k = 0;                      // D10, D11, D13: p (c / (4 pi f_c))^2
    double d2d_rx_k = 0;                  // D15: rx_k 10^(-eta_D2D / 10)
    double noise_w = 0;                   // D12
    bool interference = true;             // D13: Interference::all
    double bandwidth_hz = 0;              // D13
    double tx_power_w = 0;                // D14, D15
    double inv_c = 0;                     // D22: 1 / c
};
ChannelConstants channel_constants(const Params& p);

// D12: noise power N0 * B in W (-174 dBm/Hz over 100 MHz = -94 dBm).
inline double noise_power_w(const ChannelParams& c) noexcept {
    return std::pow(10.0, (c.noise_density_dbm_per_hz - 30.0) / 10.0) * c.bandwidth_hz;
}

// D9: elevation angle atan2(z, d_hor) in degrees; 90 straight below the UAV.
template <class T> T elevation_deg(const T& d_hor_m, double z_m) { return Ops<T>::atan2_deg(z_m, d_hor_m); }

// D9: P_LoS = 1 / (1 + a exp(-b (theta - a))), theta in degrees.
template <class T> T los_probability(const T& theta_deg, const ChannelConstants& k) {
    return 1.0 / (1.0 + k.los_a * Ops<T>::exp(-k.los_b * (theta_deg - k.los_a)));
}

// D10, D11, D13: power received from a UAV transmitting p over a link of
// squared 3-D length d2 with LoS probability p_los: p G with the mean path
// loss FSPL(d) + P_LoS eta_LoS + (1 - P_LoS) eta_NLoS written without
// logarithms, p (c / (4 pi f_c d))^2 10^(-(eta_NLoS + P_LoS (eta_LoS - eta_NLoS)) / 10).
template <class T> T d2v_received_power_w(const T& d2_m2, const T& p_los, const ChannelConstants& k) {
    return (k.rx_k / d2_m2) * Ops<T>::exp(-(std::numbers::ln10 / 10.0) * (k.eta_nlos_db + p_los * k.eta_diff_db));
}

// D15: power received by a UAV from a UAV at squared 3-D distance d2:
// p 10^(-(FSPL(d) + eta_D2D) / 10). Below 1 m (UAVs at one point, which a
// trajectory file or the greedy policy can give) FSPL is taken at 1 m, its
// reference distance, instead of growing without bound (inf / inf = NaN).
inline double d2d_received_power_w(double d2_m2, const ChannelConstants& k) noexcept {
    return k.d2d_rx_k / std::max(d2_m2, 1.0);
}

// D13: SINR = p G / (interference + N).
template <class T> T sinr(const T& signal_w, const T& interference_w, double noise_w) {
    return signal_w / (interference_w + noise_w);
}

// D13: Shannon rate B log2(1 + SINR).
template <class T> T shannon_rate_bps(const T& sinr, double bandwidth_hz) {
    return bandwidth_hz * Ops<T>::log2(1.0 + sinr);
}

// D14, D15, D22: the time to send `bits` at `rate`, bits / C. (A kernel
// link sending four messages divides once: bits * (1 / C).)
template <class T> T transmission_s(double bits, const T& rate_bps) { return bits / rate_bps; }

} // namespace davn::models
