// SPDX-License-Identifier: MIT
#include "models/channel.hpp"

#include <cmath>
#include <numbers>

namespace davn::models {

double elevation_deg(double z_m, double d_hor_m) noexcept {
    return std::atan2(z_m, d_hor_m) * (180.0 / std::numbers::pi);
}

double los_probability(double theta_deg, const ChannelParams& c) noexcept {
    return 1.0 / (1.0 + c.los_a * std::exp(-c.los_b * (theta_deg - c.los_a)));
}

double fspl_db(double d_m, const ChannelParams& c) noexcept {
    return 20.0 * std::log10(4.0 * std::numbers::pi * c.carrier_frequency_hz * d_m / c.speed_of_light_mps);
}

double mean_path_loss_db(double z_m, double d_hor_m, const ChannelParams& c) noexcept {
    const double d = std::sqrt(z_m * z_m + d_hor_m * d_hor_m);
    const double plos = los_probability(elevation_deg(z_m, d_hor_m), c);
    return fspl_db(d, c) + plos * c.eta_los_db + (1.0 - plos) * c.eta_nlos_db;
}

double gain_from_db(double loss_db) noexcept { return std::pow(10.0, -loss_db / 10.0); }

double d2v_gain(double z_m, double d_hor_m, const ChannelParams& c) noexcept {
    const double k = c.speed_of_light_mps / (4.0 * std::numbers::pi * c.carrier_frequency_hz);
    const double d2 = z_m * z_m + d_hor_m * d_hor_m;
    const double plos = los_probability(elevation_deg(z_m, d_hor_m), c);
    const double extra_db = c.eta_nlos_db + plos * (c.eta_los_db - c.eta_nlos_db);
    return k * k / d2 * std::exp(-(std::numbers::ln10 / 10.0) * extra_db);
}

double dbm_to_w(double dbm) noexcept { return std::pow(10.0, (dbm - 30.0) / 10.0); }

double noise_power_w(const ChannelParams& c) noexcept {
    return dbm_to_w(c.noise_density_dbm_per_hz) * c.bandwidth_hz;
}

double sinr(double signal_w, double interference_w, double noise_w) noexcept {
    return signal_w / (interference_w + noise_w);
}

double sinr_of(std::span<const double> rx_w, std::size_t from, Interference model,
               double noise_w, std::size_t also_skip) noexcept {
    double interference = 0.0;
    if (model == Interference::all)
        for (std::size_t n = 0; n < rx_w.size(); ++n)
            if (n != from && n != also_skip) interference += rx_w[n];
    return sinr(rx_w[from], interference, noise_w);
}

double shannon_rate_bps(double s, double bandwidth_hz) noexcept {
    return bandwidth_hz * std::log2(1.0 + s);
}

double d2d_gain(double d_m, const ChannelParams& c) noexcept {
    const double k = c.speed_of_light_mps / (4.0 * std::numbers::pi * c.carrier_frequency_hz * d_m);
    return k * k * std::pow(10.0, -c.eta_d2d_db / 10.0);
}

double uav_distance_m(std::span<const double> x, std::span<const double> y,
                      std::span<const double> z, std::size_t a, std::size_t b) noexcept {
    const double dx = x[a] - x[b], dy = y[a] - y[b], dz = z[a] - z[b];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double d2d_rate_bps(std::span<const double> x, std::span<const double> y,
                    std::span<const double> z, std::size_t i, std::size_t m,
                    const Params& p) noexcept {
    const auto& c = p.channel;
    // Power at UAV m from every UAV n; only n != m is used.
    double signal = 0.0, interference = 0.0;
    for (std::size_t n = 0; n < x.size(); ++n) {
        if (n == m) continue;
        const double rx = p.uav.tx_power_w * d2d_gain(uav_distance_m(x, y, z, n, m), c);
        if (n == i) signal = rx;
        else if (c.interference == Interference::all) interference += rx;
    }
    return shannon_rate_bps(sinr(signal, interference, noise_power_w(c)), c.bandwidth_hz);
}

} // namespace davn::models
