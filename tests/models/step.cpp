// SPDX-License-Identifier: MIT
#include "common/error.hpp"
#include "models/rng.hpp"
#include "models/step.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace davn::models;
using Catch::WithinAbs;
using Catch::WithinRel;

namespace {

// A naive scalar re-implementation of D8-D23, written from MODEL-DECISIONS
// with the report's logarithmic forms (dB path loss, G = 10^(-PL/10),
// log2), to check the blocked, log-free kernel.
struct Naive {
    std::vector<int> serving;
    std::vector<double> sinr, rate, energy, w1, w2, mean, miss;
    std::vector<std::size_t> vehicles, in_range;
    std::vector<double> mean_delay, mean_energy, miss_share, d2d, s1, s2;
    std::size_t uncovered = 0;
    // Every link [i * n + j], with the queue of UAV i as loaded by its served vehicles.
    std::vector<double> link_sinr, link_rate, link_energy, link_w1, link_w2;
    std::vector<int> link_in_range;
};

Naive naive(const Params& p, const std::vector<double>& vx, const std::vector<double>& vy,
            const std::vector<double>& ux, const std::vector<double>& uy, const std::vector<double>& uz,
            const std::vector<double>& move) {
    const auto& c = p.channel;
    const std::size_t n = vx.size(), U = ux.size();
    const double f = c.carrier_frequency_hz, light = c.speed_of_light_mps;
    const double noise = std::pow(10.0, (c.noise_density_dbm_per_hz - 30.0) / 10.0) * c.bandwidth_hz;
    const double pw = p.uav.tx_power_w, S = 8.0 * c.message_size_bytes;
    Naive r;
    r.serving.assign(n, -1);
    for (auto* v : {&r.sinr, &r.rate, &r.energy, &r.w1, &r.w2, &r.mean, &r.miss}) v->assign(n, 0.0);
    r.vehicles.assign(U, 0);
    r.in_range.assign(U, 0);
    std::vector<double> sinr_all(n * U), d_all(n * U);
    r.link_in_range.assign(n * U, 0);
    for (std::size_t j = 0; j < n; ++j) {
        std::vector<double> g(U);
        for (std::size_t i = 0; i < U; ++i) {
            const double dh = std::hypot(vx[j] - ux[i], vy[j] - uy[i]);
            const double d = std::sqrt(dh * dh + uz[i] * uz[i]);
            const double theta = std::atan(uz[i] / dh) * 180.0 / std::numbers::pi; // atan(h / d_hor), report §2.1
            const double plos = 1.0 / (1.0 + c.los_a * std::exp(-c.los_b * (theta - c.los_a)));
            const double pl = 20.0 * std::log10(4.0 * std::numbers::pi * f * d / light) + plos * c.eta_los_db +
                              (1.0 - plos) * c.eta_nlos_db;
            g[i] = std::pow(10.0, -pl / 10.0);
            d_all[i * n + j] = d;
            if (dh <= p.uav.range_m) ++r.in_range[i];
            r.link_in_range[i * n + j] = dh <= p.uav.range_m;
        }
        double best = -1.0;
        for (std::size_t i = 0; i < U; ++i) {
            double itf = 0.0;
            if (c.interference == Interference::all)
                for (std::size_t o = 0; o < U; ++o) if (o != i) itf += pw * g[o];
            const double s = pw * g[i] / (itf + noise);
            sinr_all[i * n + j] = s;
            const double dh = std::hypot(vx[j] - ux[i], vy[j] - uy[i]);
            if (dh <= p.uav.range_m && s > best) {
                best = s;
                r.serving[j] = static_cast<int>(i);
            }
        }
        if (r.serving[j] < 0) ++r.uncovered;
        else ++r.vehicles[r.serving[j]];
    }
    // Queue (D19-D21), textbook formulas written out again.
    const auto& q = p.queue;
    double b1, b2;
    if (q.service == ServiceModel::soc) {
        b1 = 8.0 * q.safety_size_bytes / (q.soc_cores * q.soc_clock_hz);
        b2 = 8.0 * q.state_size_bytes / (q.soc_cores * q.soc_clock_hz);
    } else {
        b1 = b2 = 1.0 / q.service_rate_hz;
    }
    r.s1.assign(U, 0);
    r.s2.assign(U, 0);
    for (std::size_t i = 0; i < U; ++i) {
        const double nv = static_cast<double>(r.vehicles[i]);
        const double l1 = q.safety_rate_per_vehicle_hz * nv, l2 = q.state_rate_per_vehicle_hz * nv;
        const double r1 = l1 * b1, r2 = l2 * b2, m2 = l1 * 2 * b1 * b1 + l2 * b2 * b2;
        if (r1 + r2 >= 1.0) {
            r.s1[i] = r.s2[i] = std::numeric_limits<double>::infinity();
        } else if (q.discipline == QueueDiscipline::preemptive) {
            r.s1[i] = b1 + l1 * 2 * b1 * b1 / (2 * (1 - r1));
            r.s2[i] = b2 / (1 - r1) + m2 / (2 * (1 - r1) * (1 - r1 - r2));
        } else {
            r.s1[i] = b1 + m2 / 2 / (1 - r1);
            r.s2[i] = b2 + m2 / 2 / ((1 - r1) * (1 - r1 - r2));
        }
    }
    const auto link_delay = [&](double d, double rate, double req_bytes, double sojourn) {
        return d / light + 8.0 * req_bytes / rate + sojourn + d / light + S / rate;
    };
    for (auto* v : {&r.link_rate, &r.link_energy, &r.link_w1, &r.link_w2}) v->assign(n * U, 0.0);
    r.link_sinr = sinr_all;
    for (std::size_t i = 0; i < U; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            const std::size_t l = i * n + j;
            r.link_rate[l] = c.bandwidth_hz * std::log2(1.0 + sinr_all[l]);
            r.link_energy[l] = S / r.link_rate[l] * pw;
            r.link_w1[l] = link_delay(d_all[l], r.link_rate[l], q.safety_size_bytes, r.s1[i]);
            r.link_w2[l] = link_delay(d_all[l], r.link_rate[l], q.state_size_bytes, r.s2[i]);
        }
    r.mean_delay.assign(U, 0);
    r.miss_share.assign(U, 0);
    std::vector<double> esum(U, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
        const int i = r.serving[j];
        if (i < 0) continue;
        const double s = sinr_all[i * n + j], d = d_all[i * n + j];
        r.sinr[j] = s;
        r.rate[j] = c.bandwidth_hz * std::log2(1.0 + s);
        r.energy[j] = S / r.rate[j] * pw;
        r.w1[j] = d / light + 8.0 * q.safety_size_bytes / r.rate[j] + r.s1[i] + d / light + S / r.rate[j];
        r.w2[j] = d / light + 8.0 * q.state_size_bytes / r.rate[j] + r.s2[i] + d / light + S / r.rate[j];
        r.mean[j] = (0.2 * r.w1[j] + 2.5 * r.w2[j]) / 2.7;
        // D23 with the report's per-vehicle rates lambda1 = 0.2, lambda2 = 2.5 (sum 2.7)
        const double T = p.delay.deadline_s;
        r.miss[j] = (0.2 * (r.w1[j] > T) + 2.5 * (r.w2[j] > T)) / 2.7;
        r.mean_delay[i] += r.mean[j];
        r.miss_share[i] += r.miss[j];
        esum[i] += r.energy[j];
    }
    r.d2d.assign(U, 0);
    r.mean_energy.assign(U, 0);
    for (std::size_t i = 0; i < U; ++i) {
        for (std::size_t m = 0; m < U; ++m) {
            if (m == i) continue;
            const auto gain = [&](std::size_t a, std::size_t b) {
                const double d = std::sqrt(std::pow(ux[a] - ux[b], 2) + std::pow(uy[a] - uy[b], 2) + std::pow(uz[a] - uz[b], 2));
                return std::pow(10.0, -(20.0 * std::log10(4.0 * std::numbers::pi * f * d / light) + c.eta_d2d_db) / 10.0);
            };
            double itf = 0.0;
            if (c.interference == Interference::all)
                for (std::size_t o = 0; o < U; ++o) if (o != i && o != m) itf += pw * gain(o, m);
            r.d2d[i] += S / (c.bandwidth_hz * std::log2(1.0 + pw * gain(i, m) / (itf + noise))) * pw;
        }
        const double nv = static_cast<double>(r.vehicles[i]);
        r.mean_delay[i] = r.vehicles[i] ? r.mean_delay[i] / nv : std::numeric_limits<double>::quiet_NaN();
        r.miss_share[i] = r.vehicles[i] ? r.miss_share[i] / nv : std::numeric_limits<double>::quiet_NaN();
        r.mean_energy[i] = (r.vehicles[i] ? esum[i] / nv : 0.0) + r.d2d[i] + move[i];
    }
    return r;
}

struct Case {
    std::vector<double> vx, vy, ux, uy, uz, move, risky, blocking;
    StepInput input() const {
        return {vx, vy, ux, uy, uz, move, risky, blocking};
    }
};

Case random_case(Xoshiro256ss& rng, std::size_t n, std::size_t uavs) {
    Case c;
    for (std::size_t j = 0; j < n; ++j) {
        c.vx.push_back(-1400.0 + 2800.0 * rng.next_double());
        c.vy.push_back(-1400.0 + 2800.0 * rng.next_double());
        c.risky.push_back(std::floor(10 * rng.next_double()) * 0.4);
        c.blocking.push_back(std::floor(3 * rng.next_double()) * 0.4);
    }
    for (std::size_t i = 0; i < uavs; ++i) {
        c.ux.push_back(-1200.0 + 2400.0 * rng.next_double());
        c.uy.push_back(-1200.0 + 2400.0 * rng.next_double());
        c.uz.push_back(100.0 + 50.0 * rng.next_double());
        c.move.push_back(60.0 * rng.next_double());
    }
    return c;
}

void compare(const Params& p, const Case& c, StepResult& out) {
    evaluate_step(p, c.input(), out);
    const auto r = naive(p, c.vx, c.vy, c.ux, c.uy, c.uz, c.move);
    const std::size_t n = c.vx.size(), U = c.ux.size();
    REQUIRE(out.serving.size() == n);
    CHECK(out.uncovered == r.uncovered);
    for (std::size_t j = 0; j < n; ++j) {
        INFO("vehicle " << j);
        REQUIRE(out.serving[j] == r.serving[j]);
        if (r.serving[j] < 0) {
            CHECK(std::isnan(out.sinr[j]));
            CHECK(std::isnan(out.delay_s[j]));
            continue;
        }
        CHECK_THAT(out.sinr[j], WithinRel(r.sinr[j], 1e-11));
        CHECK_THAT(out.rate_bps[j], WithinRel(r.rate[j], 1e-11));
        CHECK_THAT(out.d2v_energy_j[j], WithinRel(r.energy[j], 1e-11));
        if (std::isinf(r.w1[j])) {
            CHECK(std::isinf(out.delay1_s[j]));
            CHECK(std::isinf(out.delay2_s[j]));
        } else {
            CHECK_THAT(out.delay1_s[j], WithinRel(r.w1[j], 1e-11));
            CHECK_THAT(out.delay2_s[j], WithinRel(r.w2[j], 1e-11));
            CHECK_THAT(out.delay_s[j], WithinRel(r.mean[j], 1e-11));
        }
        CHECK(out.miss[j] == r.miss[j]);
    }
    double risky_sum[64] = {}, blocking_sum[64] = {};
    for (std::size_t j = 0; j < n; ++j)
        if (r.serving[j] >= 0) {
            risky_sum[r.serving[j]] += c.risky[j];
            blocking_sum[r.serving[j]] += c.blocking[j];
        }
    for (std::size_t i = 0; i < U; ++i) {
        INFO("UAV " << i);
        CHECK(out.vehicles[i] == r.vehicles[i]);
        CHECK(out.in_range[i] == r.in_range[i]);
        CHECK_THAT(out.d2d_energy_sum_j[i], WithinRel(r.d2d[i], 1e-11));
        CHECK_THAT(out.mean_energy_j[i], WithinRel(r.mean_energy[i], 1e-11));
        CHECK((out.unstable[i] != 0) == std::isinf(r.s2[i]));
        if (r.vehicles[i] == 0) {
            CHECK(std::isnan(out.mean_delay_s[i]));
            CHECK(std::isnan(out.miss_share[i]));
            CHECK(std::isnan(out.mean_risky_time_s[i]));
            CHECK(out.d2v_energy_mean_j[i] == 0.0);
            continue;
        }
        if (std::isinf(r.s2[i])) CHECK(std::isinf(out.mean_delay_s[i]));
        else CHECK_THAT(out.mean_delay_s[i], WithinRel(r.mean_delay[i], 1e-11));
        CHECK_THAT(out.miss_share[i], WithinRel(r.miss_share[i], 1e-12));
        CHECK_THAT(out.mean_risky_time_s[i], WithinRel(risky_sum[i] / static_cast<double>(r.vehicles[i]), 1e-12));
        CHECK_THAT(out.mean_blocking_time_s[i], WithinRel(blocking_sum[i] / static_cast<double>(r.vehicles[i]), 1e-12));
    }
}

} // namespace

TEST_CASE("step kernel against a naive scalar implementation", "[models][step]") {
    auto rng = uav_stream(2024, 0);
    StepResult out; // reused across all cases, as the replay does
    Params p;
    SECTION("defaults, many sizes (block tails, n growing and shrinking)") {
        for (std::size_t n : {1u, 15u, 16u, 17u, 63u, 64u, 65u, 300u, 7u, 1000u, 129u}) compare(p, random_case(rng, n, 4), out);
    }
    SECTION("interference none, non-preemptive") {
        p.channel.interference = Interference::none;
        p.queue.discipline = QueueDiscipline::nonpreemptive;
        for (int k = 0; k < 5; ++k) compare(p, random_case(rng, 200, 4), out);
    }
    SECTION("service rate mu: loaded and unstable queues") {
        p.queue.service = ServiceModel::rate;
        p.uav.range_m = 2000; // everyone in range: about 150 vehicles per UAV, load >= 1
        for (std::size_t n : {40u, 200u, 600u}) compare(p, random_case(rng, n, 4), out);
    }
    SECTION("deadline near the delays") {
        p.queue.service = ServiceModel::rate;
        p.delay.deadline_s = 0.2;
        compare(p, random_case(rng, 300, 4), out);
    }
    SECTION("other UAV counts") {
        for (std::size_t u : {1u, 2u, 7u}) {
            Params q = p;
            q.uav.count = static_cast<int>(u);
            q.uav.speeds_kmh.assign(u, 10.0);
            for (auto* v : {&q.trajectory.center_x_m, &q.trajectory.center_y_m, &q.trajectory.semi_axis_a_m,
                            &q.trajectory.semi_axis_b_m, &q.trajectory.rotation_deg})
                v->assign(u, 100.0);
            validate(q);
            compare(q, random_case(rng, 150, u), out);
        }
    }
}

namespace {

// Two tight clusters: 20 vehicles within 15 m of UAV 0's ground point and 5
// near UAV 1's, so the delays of one UAV's vehicles differ by far less than
// the gap between their two classes.
Case clustered_case(Xoshiro256ss& rng) {
    Case c;
    c.ux = {0, 637, 0, -637};
    c.uy = {637, 0, -637, 0};
    c.uz = {100, 110, 120, 130};
    c.move = {0, 0, 0, 0};
    for (std::size_t j = 0; j < 25; ++j) {
        const std::size_t i = j < 20 ? 0 : 1;
        c.vx.push_back(c.ux[i] - 15.0 + 30.0 * rng.next_double());
        c.vy.push_back(c.uy[i] - 15.0 + 30.0 * rng.next_double());
        c.risky.push_back(0.0);
        c.blocking.push_back(0.0);
    }
    return c;
}

// Sets the deadline halfway between the lower class's largest delay and the
// higher class's smallest over UAV 0's vehicles (delays from the naive
// implementation), checks every vehicle and UAV against it, and that all of
// UAV 0's vehicles miss exactly the expected share.
void check_partial_miss(Params& p, const Case& c, bool state_misses, StepResult& out) {
    const auto r = naive(p, c.vx, c.vy, c.ux, c.uy, c.uz, c.move);
    REQUIRE(r.vehicles[0] == 20);
    REQUIRE(std::isfinite(r.s2[0]));
    double lower = 0.0, upper = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < c.vx.size(); ++j) {
        if (r.serving[j] != 0) continue;
        lower = std::max(lower, state_misses ? r.w1[j] : r.w2[j]);
        upper = std::min(upper, state_misses ? r.w2[j] : r.w1[j]);
    }
    INFO("lower class up to " << lower << " s, higher class from " << upper << " s");
    REQUIRE(lower < upper);
    p.delay.deadline_s = 0.5 * (lower + upper);
    compare(p, c, out);
    // D23: (lambda1 [W1 > T] + lambda2 [W2 > T]) / (lambda1 + lambda2) with
    // the report's lambda1 = 0.2, lambda2 = 2.5: 2.5 / 2.7 when only the state
    // request misses, 0.2 / 2.7 when only the safety request does.
    const double expected = state_misses ? 2.5 / 2.7 : 0.2 / 2.7;
    for (std::size_t j = 0; j < c.vx.size(); ++j)
        if (out.serving[j] == 0) CHECK_THAT(out.miss[j], WithinRel(expected, 1e-15));
    CHECK_THAT(out.miss_share[0], WithinRel(expected, 1e-14));
}

} // namespace

TEST_CASE("deadline between the two classes' delays: partial misses (D23)", "[models][step]") {
    auto rng = uav_stream(31, 2);
    StepResult out;
    Params p;
    SECTION("service rate mu = 250: W1 < T < W2, only the state request misses") {
        // 20 vehicles: load 20 * 2.7 / 250 = 0.216, S2 - S1 ~ 0.6 ms >> the spread of W
        p.queue.service = ServiceModel::rate;
        check_partial_miss(p, clustered_case(rng), true, out);
    }
    SECTION("SoC service, microsecond deadline: W2 < T < W1, only the safety request misses") {
        // W1 - W2 = (4096 - 256) / C + S1 - S2 ~ 3.5 us (C ~ 1.2 Gbit/s), spread ~ 0.03 us
        check_partial_miss(p, clustered_case(rng), false, out);
    }
}

TEST_CASE("step kernel edge cases", "[models][step]") {
    const Params p;
    StepResult out;
    SECTION("zero vehicles") {
        Case c;
        c.ux = {0, 637, 0, -637};
        c.uy = {637, 0, -637, 0};
        c.uz = {100, 110, 120, 130};
        c.move = {1, 2, 3, 4};
        evaluate_step(p, c.input(), out);
        CHECK(out.serving.empty());
        CHECK(out.uncovered == 0);
        const auto r = naive(p, {}, {}, c.ux, c.uy, c.uz, c.move);
        for (std::size_t i = 0; i < 4; ++i) {
            CHECK(out.vehicles[i] == 0);
            CHECK(std::isnan(out.mean_delay_s[i])); // D27: means over zero vehicles are NaN
            CHECK(out.d2v_energy_mean_j[i] == 0.0); // D18: except the energy's first term
            CHECK_THAT(out.mean_energy_j[i], WithinRel(r.d2d[i] + c.move[i], 1e-11));
            CHECK_FALSE(out.unstable[i]);
        }
    }
    SECTION("vehicle straight below a UAV") {
        Case c;
        c.vx = {0.0};
        c.vy = {637.0};
        c.ux = {0, 637, 0, -637};
        c.uy = {637, 0, -637, 0};
        c.uz = {100, 100, 100, 100};
        c.move = {0, 0, 0, 0};
        Params none = p;
        none.channel.interference = Interference::none;
        evaluate_step(none, c.input(), out);
        REQUIRE(out.serving[0] == 0);
        // tests/models/channel.cpp hand calculation: SNR 5509.18, C = 1.2428e9 bit/s, E = 9.228e-7 J
        CHECK_THAT(out.sinr[0], WithinRel(5509.182312484645, 1e-10));
        CHECK_THAT(out.rate_bps[0], WithinRel(1242788433.7935147, 1e-11));
        CHECK_THAT(out.d2v_energy_j[0], WithinRel(9.228280283388528e-07, 1e-10));
        // W2 = 2 * 100 / 3e8 + (256 + 4096) / C + S2 with S2 for one vehicle (D21/D22)
        const double C = 1242788433.7935147;
        const double b1 = 4096 / 8.6e9, b2 = 256 / 8.6e9, r1 = 0.2 * b1, r2 = 2.5 * b2;
        const double s2 = b2 / (1 - r1) + (0.2 * 2 * b1 * b1 + 2.5 * b2 * b2) / (2 * (1 - r1) * (1 - r1 - r2));
        CHECK_THAT(out.delay2_s[0], WithinRel(200.0 / 3e8 + 4352.0 / C + s2, 1e-10));
        CHECK(out.vehicles[0] == 1);
        CHECK(out.in_range[1] == 0); // 900 m away from UAV 2's ground point
    }
    SECTION("tie on SINR goes to the lowest index (D8)") {
        Case c;
        c.vx = {0.0};
        c.vy = {0.0};
        c.ux = {100, -100, 0, 0};
        c.uy = {0, 0, 100, -100};
        c.uz = {120, 120, 120, 120};
        c.move = {0, 0, 0, 0};
        evaluate_step(p, c.input(), out);
        CHECK(out.serving[0] == 0);
        CHECK(out.in_range[0] == 1);
    }
    SECTION("out of every range") {
        Case c;
        c.vx = {5000.0};
        c.vy = {0.0};
        c.ux = {0, 637, 0, -637};
        c.uy = {637, 0, -637, 0};
        c.uz = {100, 100, 100, 100};
        c.move = {0, 0, 0, 0};
        evaluate_step(p, c.input(), out);
        CHECK(out.serving[0] == -1);
        CHECK(out.uncovered == 1);
        CHECK(std::isnan(out.rate_bps[0]));
    }
    SECTION("range boundary: 500 m is in, 500.001 m is out (D8)") {
        Case c;
        c.vx = {500.0, 500.001};
        c.vy = {0.0, 0.0};
        c.ux = {0};
        c.uy = {0};
        c.uz = {100};
        c.move = {0};
        Params one = p;
        one.uav.count = 1;
        one.uav.speeds_kmh = {5};
        for (auto* v : {&one.trajectory.center_x_m, &one.trajectory.center_y_m, &one.trajectory.semi_axis_a_m,
                        &one.trajectory.semi_axis_b_m, &one.trajectory.rotation_deg})
            v->assign(1, 1.0);
        evaluate_step(one, c.input(), out);
        CHECK(out.serving[0] == 0);
        CHECK(out.serving[1] == -1);
    }
    SECTION("mismatched spans") {
        Case c;
        c.vx = {1.0, 2.0};
        c.vy = {1.0};
        c.ux = {0, 637, 0, -637};
        c.uy = {637, 0, -637, 0};
        c.uz = {100, 100, 100, 100};
        c.move = {0, 0, 0, 0};
        CHECK_THROWS_MATCHES(evaluate_step(p, c.input(), out), davn::Error,
                             Catch::Message("cannot evaluate step: 'vehicle_y_m' has 1 entries, expected 2"));
    }
}

TEST_CASE("evaluate_links agrees with evaluate_step on the serving links", "[models][step]") {
    const Params p;
    auto rng = uav_stream(77, 1);
    StepResult s;
    LinkResult l;
    for (std::size_t n : {10u, 300u}) {
        const auto c = random_case(rng, n, 4);
        evaluate_step(p, c.input(), s);
        evaluate_links(p, c.input(), l);
        CHECK(l.serving == s.serving);
        CHECK(l.vehicles == s.vehicles);
        for (std::size_t j = 0; j < n; ++j) {
            const int i = s.serving[j];
            if (i < 0) continue;
            CHECK(l.in_range[i * n + j] == 1);
            CHECK(l.sinr[i * n + j] == s.sinr[j]);
            CHECK(l.rate_bps[i * n + j] == s.rate_bps[j]);
            CHECK(l.delay1_s[i * n + j] == s.delay1_s[j]);
            CHECK(l.delay2_s[i * n + j] == s.delay2_s[j]);
            CHECK(l.d2v_energy_j[i * n + j] == s.d2v_energy_j[j]);
        }
        // Every link, serving or not (out of range too), matches the scalar formulas.
        const auto r = naive(p, c.vx, c.vy, c.ux, c.uy, c.uz, c.move);
        std::size_t non_serving = 0;
        for (std::size_t i = 0; i < 4; ++i)
            for (std::size_t j = 0; j < n; ++j) {
                const std::size_t at = i * n + j;
                INFO("UAV " << i << ", vehicle " << j);
                non_serving += s.serving[j] != static_cast<int>(i);
                CHECK(l.in_range[at] == r.link_in_range[at]);
                CHECK_THAT(l.sinr[at], WithinRel(r.link_sinr[at], 1e-11));
                CHECK_THAT(l.rate_bps[at], WithinRel(r.link_rate[at], 1e-11));
                CHECK_THAT(l.d2v_energy_j[at], WithinRel(r.link_energy[at], 1e-11));
                CHECK_THAT(l.delay1_s[at], WithinRel(r.link_w1[at], 1e-11));
                CHECK_THAT(l.delay2_s[at], WithinRel(r.link_w2[at], 1e-11));
            }
        CHECK(non_serving >= 3 * n); // each vehicle has at most one serving UAV
    }
}

TEST_CASE("the kernel is deterministic and keeps no state", "[models][step]") {
    const Params p;
    auto rng = uav_stream(5, 5);
    const auto a = random_case(rng, 500, 4), b = random_case(rng, 20, 4);
    StepResult fresh, reused;
    evaluate_step(p, a.input(), fresh);
    const auto first = fresh.delay_s;
    evaluate_step(p, b.input(), reused); // small step first, then grow
    evaluate_step(p, a.input(), reused);
    REQUIRE(first.size() == reused.delay_s.size());
    for (std::size_t j = 0; j < first.size(); ++j)
        if (!std::isnan(first[j])) CHECK(first[j] == reused.delay_s[j]); // bit for bit
    CHECK(fresh.mean_energy_j == reused.mean_energy_j);
}
