// SPDX-License-Identifier: MIT
// D9-D15 (models/channel.hpp), the definitions the step kernel evaluates,
// against hand calculations and against the report's logarithmic forms.
#include "models/channel.hpp"
#include "models/energy.hpp"
#include "models/step.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using namespace davn::models;
using Catch::WithinAbs;
using Catch::WithinRel;

namespace {

// The report's forms (D10, D11), written out with logarithms.
double fspl_db(double d, const ChannelParams& c) {
    return 20.0 * std::log10(4.0 * std::numbers::pi * c.carrier_frequency_hz * d / c.speed_of_light_mps);
}
double report_received_power_w(double z, double d_hor, const Params& p) {
    const auto& c = p.channel;
    const double theta = std::atan(z / d_hor) * 180.0 / std::numbers::pi;  // atan(h / d_hor), report §2.1
    const double plos = 1.0 / (1.0 + c.los_a * std::exp(-c.los_b * (theta - c.los_a)));
    const double pl = fspl_db(std::hypot(z, d_hor), c) + plos * c.eta_los_db + (1.0 - plos) * c.eta_nlos_db;
    return p.uav.tx_power_w * std::pow(10.0, -pl / 10.0);
}

} // namespace

TEST_CASE("elevation angle (D9)", "[models][channel]") {
    struct Row { double z, d_hor, deg; };
    const Row rows[] = {
        {100.0, 0.0, 90.0},    // straight below the UAV
        {100.0, 100.0, 45.0},  // atan(1)
        {100.0, 173.20508075688772, 30.0}, // tan(30 deg) = 1/sqrt(3)
        {150.0, 1e12, 0.0},    // far away: atan(1.5e-10) -> 8.6e-9 degrees
    };
    for (const auto& r : rows) CHECK_THAT(elevation_deg(r.d_hor, r.z), WithinAbs(r.deg, 1e-6));
}

TEST_CASE("LoS probability (D9, a = 14.39, b = 0.13)", "[models][channel]") {
    const auto k = channel_constants(Params{});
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
    for (const auto& r : rows) CHECK_THAT(los_probability(r.deg, k), WithinRel(r.p, 1e-12));
}

TEST_CASE("received power, path loss and noise (D10-D12)", "[models][channel]") {
    const Params p;
    const auto k = channel_constants(p);
    // Straight below at 100 m: FSPL = 20 log10(4 pi 2.4e9 * 100 / 3e8) = 80.046 dB,
    // PL = 80.046 + P_LoS * 1 + (1 - P_LoS) * 20 with P_LoS(90) = 0.99923: 81.0607 dB,
    // G = 10^(-PL/10) = 7.8330e-9 (hand calculation), received 0.28 W * G.
    CHECK_THAT(fspl_db(100.0, p.channel), WithinRel(80.0459970202808, 1e-12));
    const double plos = los_probability(90.0, k);
    CHECK_THAT(d2v_received_power_w(100.0 * 100.0, plos, k), WithinRel(0.28 * 7.83301779459515e-09, 1e-11));
    // The log-free form equals the report's form everywhere in and out of range.
    for (double d : {1.0, 50.0, 300.0, 499.0, 2000.0})
        for (double z : {100.0, 125.0, 150.0})
            CHECK_THAT(d2v_received_power_w(d * d + z * z, los_probability(elevation_deg(d, z), k), k),
                       WithinRel(report_received_power_w(z, d, p), 1e-12));
    // D12: -174 dBm/Hz over 100 MHz = -94 dBm = 3.98e-13 W
    CHECK_THAT(noise_power_w(p.channel), WithinRel(3.981071705534985e-13, 1e-12));
    CHECK_THAT(k.noise_w, WithinRel(3.981071705534985e-13, 1e-12));
}

TEST_CASE("SINR and Shannon rate (D13)", "[models][channel]") {
    const auto k = channel_constants(Params{});
    // Hand calculation for the vehicle straight below a UAV at 100 m with no
    // interference: SNR = 0.28 G / N = 5509.18, C = 1e8 log2(1 + SNR) = 1.2428e9 bit/s.
    const double rx = d2v_received_power_w(1e4, los_probability(90.0, k), k);
    const double snr = sinr(rx, 0.0, k.noise_w);
    CHECK_THAT(snr, WithinRel(5509.182312484645, 1e-10));
    CHECK_THAT(shannon_rate_bps(snr, k.bandwidth_hz), WithinRel(1242788433.7935147, 1e-12));
    CHECK_THAT(shannon_rate_bps(1.0, 1e8), WithinRel(1e8, 1e-15)); // log2(2) = 1
    CHECK(shannon_rate_bps(0.0, 1e8) == 0.0);
    // An interferer as strong as the signal, no noise: SINR 1.
    CHECK_THAT(sinr(2e-9, 2e-9, 0.0), WithinRel(1.0, 1e-15));
    // D14: 4096 bit at 1.2428e9 bit/s: 3.2958e-6 s (hand calculation, python3).
    CHECK_THAT(transmission_s(4096.0, 1242788433.7935147), WithinRel(3.295814386924474e-06, 1e-12));
}

TEST_CASE("D2D links in the kernel (D15)", "[models][channel][step]") {
    Params p;
    const auto k = channel_constants(p);
    // PL = FSPL(d) + 1 dB: at 100 m 81.046 dB.
    CHECK_THAT(d2d_received_power_w(1e4, k), WithinRel(0.28 * std::pow(10.0, -81.0459970202808 / 10.0), 1e-12));
    // Three UAVs; the 3-D distance of UAVs 0 and 1 is sqrt(900 + 1600 + 14400) = 130 m.
    p.uav.count = 3;
    p.uav.speeds_kmh = {0, 0, 0};
    for (auto* v : {&p.trajectory.center_x_m, &p.trajectory.center_y_m, &p.trajectory.semi_axis_a_m,
                    &p.trajectory.semi_axis_b_m, &p.trajectory.rotation_deg})
        v->assign(3, 1.0);
    const std::vector<double> x = {0.0, 30.0, 1000.0}, y = {0.0, 40.0, 0.0}, z = {100.0, 220.0, 150.0}, move(3, 0.0);
    StepResult out;
    evaluate_step(p, {{}, {}, x, y, z, move, {}, {}}, out);
    // The report's form for the link a -> b with the UAVs other than a and b interfering:
    const double n0 = noise_power_w(p.channel);
    const auto power = [&](std::size_t a, std::size_t b) {
        const double d = std::sqrt(std::pow(x[a] - x[b], 2) + std::pow(y[a] - y[b], 2) + std::pow(z[a] - z[b], 2));
        return 0.28 * std::pow(10.0, -(fspl_db(d, p.channel) + 1.0) / 10.0);
    };
    const auto energy = [&](std::size_t a, std::size_t b, bool interference) {
        double itf = 0.0;
        for (std::size_t o = 0; o < 3; ++o)
            if (interference && o != a && o != b) itf += power(o, b);
        const double rate = 1e8 * std::log2(1.0 + power(a, b) / (itf + n0));
        return 4096.0 / rate * 0.28;  // D14/D15: (8 S / C) p
    };
    CHECK_THAT(out.d2d_energy_sum_j[0], WithinRel(energy(0, 1, true) + energy(0, 2, true), 1e-12));
    CHECK_THAT(out.d2d_energy_sum_j[2], WithinRel(energy(2, 0, true) + energy(2, 1, true), 1e-12));
    p.channel.interference = Interference::none;
    evaluate_step(p, {{}, {}, x, y, z, move, {}, {}}, out);
    CHECK_THAT(out.d2d_energy_sum_j[0], WithinRel(energy(0, 1, false) + energy(0, 2, false), 1e-12));

    SECTION("UAVs at one point: FSPL at its 1 m reference distance, finite") {
        // At 1 m: FSPL = 80.046 - 40 dB (the value at 100 m above, less 20 log10 100).
        CHECK(d2d_received_power_w(0.0, k) == d2d_received_power_w(1.0, k));
        CHECK(d2d_received_power_w(0.25, k) == d2d_received_power_w(1.0, k));
        CHECK_THAT(d2d_received_power_w(1.0, k), WithinRel(0.28 * std::pow(10.0, -41.0459970202808 / 10.0), 1e-12));
        const std::vector<double> same(3, 10.0), high(3, 120.0);
        p.channel.interference = Interference::all;
        evaluate_step(p, {{}, {}, same, same, high, move, {}, {}}, out);
        for (std::size_t i = 0; i < 3; ++i) {
            INFO(i);
            CHECK(std::isfinite(out.d2d_energy_sum_j[i]));
            CHECK(out.d2d_energy_sum_j[i] > 0.0);
        }
    }
}
