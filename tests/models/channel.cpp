// SPDX-License-Identifier: MIT
#include "models/channel.hpp"
#include "models/energy.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace davn::models;
using Catch::WithinAbs;
using Catch::WithinRel;

TEST_CASE("elevation angle", "[models][channel]") {
    struct Row { double z, d_hor, deg; };
    const Row rows[] = {
        {100.0, 0.0, 90.0},    // straight below the UAV
        {100.0, 100.0, 45.0},  // atan(1)
        {100.0, 173.20508075688772, 30.0}, // tan(30 deg) = 1/sqrt(3)
        {150.0, 1e12, 0.0},    // far away: atan(1.5e-10) -> 8.6e-9 degrees
    };
    for (const auto& r : rows) CHECK_THAT(elevation_deg(r.z, r.d_hor), WithinAbs(r.deg, 1e-6));
}

TEST_CASE("LoS probability (D9, a = 14.39, b = 0.13)", "[models][channel]") {
    const ChannelParams c;
    // Hand calculation 1 / (1 + 14.39 exp(-0.13 (theta - 14.39))), python3 math.
    struct Row { double deg, p; };
    const Row rows[] = {
        {0.0, 0.010589634594982222},
        {14.39, 1.0 / 15.39},  // exponent 0: 1 / (1 + a)
        {30.0, 0.3458721732233219},
        {45.0, 0.7879757197187084},
        {60.0, 0.9631291581711355},
        {90.0, 0.9992256921983167},
    };
    for (const auto& r : rows) CHECK_THAT(los_probability(r.deg, c), WithinRel(r.p, 1e-12));
}

TEST_CASE("free-space path loss (D10)", "[models][channel]") {
    const ChannelParams c;
    // 20 log10(4 pi 2.4e9 * 100 / 3e8) = 20 log10(10053.096) = 80.0460 dB (hand calculation)
    CHECK_THAT(fspl_db(100.0, c), WithinRel(80.0459970202808, 1e-12));
    // Ten times the distance adds 20 dB.
    CHECK_THAT(fspl_db(1000.0, c), WithinRel(100.0459970202808, 1e-12));
}

TEST_CASE("mean path loss, gain and noise (D10-D12)", "[models][channel]") {
    const ChannelParams c;
    // Straight below at 100 m: FSPL 80.046 + P_LoS * 1 + (1 - P_LoS) * 20, P_LoS(90) = 0.99923
    const double pl = mean_path_loss_db(100.0, 0.0, c);
    CHECK_THAT(pl, WithinRel(81.06070886851278, 1e-12));
    // G = 10^(-PL/10) (D11), hand calculation 7.8330e-9
    CHECK_THAT(gain_from_db(pl), WithinRel(7.83301779459515e-09, 1e-11));
    // The log-free form gives the same gain.
    for (double d : {0.0, 50.0, 300.0, 499.0, 2000.0})
        for (double z : {100.0, 125.0, 150.0})
            CHECK_THAT(d2v_gain(z, d, c), WithinRel(gain_from_db(mean_path_loss_db(z, d, c)), 1e-12));
    // D12: -174 dBm/Hz over 100 MHz = -94 dBm = 3.98e-13 W
    CHECK_THAT(noise_power_w(c), WithinRel(3.981071705534985e-13, 1e-12));
    CHECK_THAT(dbm_to_w(-94.0), WithinRel(3.981071705534985e-13, 1e-12));
    CHECK_THAT(dbm_to_w(30.0), WithinRel(1.0, 1e-15)); // 30 dBm = 1 W
}

TEST_CASE("SINR and Shannon rate (D13)", "[models][channel]") {
    const ChannelParams c;
    // Hand calculation for the vehicle straight below a UAV at 100 m with no
    // interference: SNR = 0.28 G / N = 5509.18, C = 1e8 log2(1 + SNR) = 1.2428e9 bit/s.
    const double g = gain_from_db(mean_path_loss_db(100.0, 0.0, c));
    const double snr = sinr(0.28 * g, 0.0, noise_power_w(c));
    CHECK_THAT(snr, WithinRel(5509.182312484645, 1e-10));
    CHECK_THAT(shannon_rate_bps(snr, c.bandwidth_hz), WithinRel(1242788433.7935147, 1e-12));
    CHECK_THAT(shannon_rate_bps(1.0, 1e8), WithinRel(1e8, 1e-15)); // log2(2) = 1
    CHECK(shannon_rate_bps(0.0, 1e8) == 0.0);

    // "all" sums the other UAVs; "none" ignores them.
    const std::vector<double> rx = {1e-9, 2e-9, 4e-9};
    CHECK_THAT(sinr_of(rx, 1, Interference::all, 1e-9), WithinRel(2e-9 / (5e-9 + 1e-9), 1e-15));
    CHECK_THAT(sinr_of(rx, 1, Interference::none, 1e-9), WithinRel(2.0, 1e-15));
    CHECK_THAT(sinr_of(rx, 0, Interference::all, 1e-9, 2), WithinRel(1e-9 / (2e-9 + 1e-9), 1e-15));
}

TEST_CASE("D2D links (D15)", "[models][channel]") {
    Params p;
    const ChannelParams& c = p.channel;
    // PL = FSPL(d) + 1 dB at d = 100 m: 81.046 dB
    CHECK_THAT(d2d_gain(100.0, c), WithinRel(std::pow(10.0, -81.0459970202808 / 10.0), 1e-12));
    // 3-D distance: (0,0,100) to (30,40,220): sqrt(900 + 1600 + 14400) = 130
    const std::vector<double> x = {0.0, 30.0, 1000.0}, y = {0.0, 40.0, 0.0}, z = {100.0, 220.0, 150.0};
    CHECK_THAT(uav_distance_m(x, y, z, 0, 1), WithinRel(130.0, 1e-15));
    // Rate 0 -> 1: signal p G(130 m), interferer UAV 2 -> 1 (UAVs other than 0 and 1).
    const double n0 = noise_power_w(c);
    const double sig = 0.28 * d2d_gain(130.0, c);
    const double itf = 0.28 * d2d_gain(uav_distance_m(x, y, z, 2, 1), c);
    CHECK_THAT(d2d_rate_bps(x, y, z, 0, 1, p), WithinRel(1e8 * std::log2(1.0 + sig / (itf + n0)), 1e-12));
    p.channel.interference = Interference::none;
    CHECK_THAT(d2d_rate_bps(x, y, z, 0, 1, p), WithinRel(1e8 * std::log2(1.0 + sig / n0), 1e-12));
    // Energy sums: E = 8 S / C p over the other UAVs.
    std::vector<double> sums(3);
    d2d_energy_sums(x, y, z, p, sums);
    const double e01 = 4096.0 / d2d_rate_bps(x, y, z, 0, 1, p) * 0.28;
    const double e02 = 4096.0 / d2d_rate_bps(x, y, z, 0, 2, p) * 0.28;
    CHECK_THAT(sums[0], WithinRel(e01 + e02, 1e-14));
}
