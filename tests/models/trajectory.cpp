// SPDX-License-Identifier: MIT
#include "models/energy.hpp"
#include "models/rng.hpp"
#include "models/trajectory.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace davn::models;
using Catch::WithinAbs;
using Catch::WithinRel;

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// The eccentric angle of a point on UAV i's ellipse, recovered from (x, y)
// alone, and the arc length between two angles by composite Simpson on
// |r'(phi)| = sqrt(a^2 sin^2 + b^2 cos^2) -- independent of the code's
// Gauss-Legendre table and Newton inversion.
double angle_of(const Params& p, std::size_t i, double x, double y) {
    const auto& t = p.trajectory;
    const double r = t.rotation_deg[i] * std::numbers::pi / 180.0;
    const double dx = x - t.center_x_m[i], dy = y - t.center_y_m[i];
    const double u = std::cos(r) * dx + std::sin(r) * dy, v = -std::sin(r) * dx + std::cos(r) * dy;
    return std::atan2(v / t.semi_axis_b_m[i], u / t.semi_axis_a_m[i]);
}
double simpson_arc(double a, double b, double from, double to, int n = 64) {
    const auto f = [&](double phi) { return std::sqrt(a * a * std::sin(phi) * std::sin(phi) + b * b * std::cos(phi) * std::cos(phi)); };
    const double h = (to - from) / n;
    double s = f(from) + f(to);
    for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(from + k * h);
    return s * h / 3.0;
}

void check_horizontal(const Params& p, std::size_t steps) {
    for (std::size_t i = 0; i < uav_count(p); ++i) {
        const auto tr = uav_trajectory(p, i, 1, steps);
        const double a = p.trajectory.semi_axis_a_m[i], b = p.trajectory.semi_axis_b_m[i];
        const double r = p.trajectory.rotation_deg[i] * std::numbers::pi / 180.0;
        const double step_arc = p.uav.speeds_kmh[i] / 3.6 * p.scenario.step_s; // D5: v * 0.4 s
        // D5: start at phase 0, the point C + R (a, 0)
        CHECK_THAT(tr.x_m[0], WithinAbs(p.trajectory.center_x_m[i] + a * std::cos(r), 1e-9));
        CHECK_THAT(tr.y_m[0], WithinAbs(p.trajectory.center_y_m[i] + a * std::sin(r), 1e-9));
        double worst_arc = 0.0, worst_ellipse = 0.0;
        for (std::size_t t = 0; t + 1 < steps; ++t) {
            double from = angle_of(p, i, tr.x_m[t], tr.y_m[t]);
            double to = angle_of(p, i, tr.x_m[t + 1], tr.y_m[t + 1]);
            if (to < from) to += two_pi; // counter-clockwise, across the wrap
            worst_arc = std::max(worst_arc, std::abs(simpson_arc(a, b, from, to) / step_arc - 1.0));
            // Ellipse equation in the UAV's frame.
            const double dx = tr.x_m[t] - p.trajectory.center_x_m[i], dy = tr.y_m[t] - p.trajectory.center_y_m[i];
            const double xe = std::cos(r) * dx + std::sin(r) * dy, ye = -std::sin(r) * dx + std::cos(r) * dy;
            worst_ellipse = std::max(worst_ellipse, std::abs(xe * xe / (a * a) + ye * ye / (b * b) - 1.0));
        }
        INFO("UAV " << i << " worst relative arc error " << worst_arc << ", ellipse residual " << worst_ellipse);
        CHECK(worst_arc < 1e-6);
        CHECK(worst_ellipse < 1e-12);
    }
}

} // namespace

TEST_CASE("ellipse arc length table", "[models][trajectory]") {
    // Perimeter of a = 637, b = 318.5, 4 a E(e^2) = 3085.7708 m, here by
    // Ramanujan's second approximation (error ~1e-10 relative at this eccentricity)
    const double a = 637.0, b = 318.5, h = (a - b) * (a - b) / ((a + b) * (a + b));
    const double ramanujan = std::numbers::pi * (a + b) * (1.0 + 3.0 * h / (10.0 + std::sqrt(4.0 - 3.0 * h)));
    const Ellipse e(0, 0, a, b, 0);
    CHECK_THAT(e.perimeter_m(), WithinRel(ramanujan, 1e-8));
    // A circle: phase = s / r.
    const Ellipse c(0, 0, 100, 100, 0);
    CHECK_THAT(c.perimeter_m(), WithinRel(two_pi * 100, 1e-13));
    CHECK_THAT(c.phase_at(50.0), WithinRel(0.5, 1e-13));
    CHECK_THAT(c.phase_at(two_pi * 100 + 50.0), WithinRel(0.5, 1e-12)); // whole laps removed
    // Quarter of the ellipse ends at phi = pi/2 by symmetry.
    CHECK_THAT(e.phase_at(e.perimeter_m() / 4), WithinRel(std::numbers::pi / 2, 1e-12));
    CHECK_THAT(e.arc_length_m(e.phase_at(1234.5)), WithinRel(1234.5, 1e-12));
}

TEST_CASE("horizontal motion is arc-length exact (D4, D5)", "[models][trajectory]") {
    Params p;
    SECTION("the report's ellipses") { check_horizontal(p, 9000); }
    SECTION("rotated ellipses and other speeds") {
        p.trajectory.rotation_deg = {0, 90, 30, -90};
        p.uav.speeds_kmh = {1, 36, 72, 100};
        check_horizontal(p, 4000);
    }
}

TEST_CASE("vertical random walk (D6)", "[models][trajectory]") {
    Params p;
    const double dz = 10.0 / 3.6 * 0.4; // D6: 1.111 m
    for (std::size_t i = 0; i < 4; ++i) {
        const auto tr = uav_trajectory(p, i, 7, 20000);
        CHECK(tr.z_m[0] == 125.0); // z0
        CHECK(tr.heading[0] == 0);
        CHECK(tr.move_energy_j[0] == 0.0); // D17: E_move[0] = 0
        const double v = p.uav.speeds_kmh[i] / 3.6;
        bool ok = true;
        for (std::size_t t = 1; t < tr.z_m.size(); ++t) {
            const double step = tr.z_m[t] - tr.z_m[t - 1];
            ok = ok && tr.z_m[t] >= 100.0 && tr.z_m[t] <= 150.0;
            const int expect = std::abs(step) < 1e-9 ? 0 : step > 0 ? 1 : -1;
            ok = ok && tr.heading[t] == expect;
            ok = ok && (expect == 0 || std::abs(std::abs(step) - dz) < 1e-9);
            // D17 per step
            const double e = propulsion_power_w(v, p.energy) * 0.4 + 20.0 * std::max(step, 0.0);
            ok = ok && std::abs(tr.move_energy_j[t] - e) <= 1e-12 * e;
        }
        CHECK(ok);
    }
}

TEST_CASE("the walk stays put at the bounds and still uses the draw (D6)", "[models][trajectory]") {
    const Params p;
    constexpr std::size_t uav = 4 - 1, steps = 20000; // UAV 4 (1-based), seed 1
    const auto tr = uav_trajectory(p, uav, 1, steps);
    const double dz = 10.0 / 3.6 * 0.4; // D6: 1.111 m
    // The highest and lowest levels of Z = [100, 150] around z0 = 125:
    // floor(25 / dz) = 22, so 125 + 22 dz = 149.44 and 125 - 22 dz = 100.56.
    const double top = 125.0 + 22.0 * dz, bottom = 125.0 - 22.0 * dz;

    // (b) The walk re-done from the raw stream: xoshiro256** words of
    // uav_stream(1, 3), mapped to [0,1) by hand as (x >> 11) * 2^-53 (D7),
    // one draw at every t >= 1 whether or not the move is made.
    auto rng = uav_stream(1, uav);
    long level = 0;
    std::size_t mismatches = 0, stays_top = 0, stays_bottom = 0, stays_elsewhere = 0;
    for (std::size_t t = 0; t < steps; ++t) {
        int heading = 0;
        bool up = false;
        if (t >= 1) {
            const double u = static_cast<double>(rng.next() >> 11) / 9007199254740992.0; // 2^53
            up = u < 0.5;
            const long next = level + (up ? 1 : -1);
            if (next >= -22 && next <= 22) {
                level = next;
                heading = up ? 1 : -1;
            }
        }
        const double z = 125.0 + static_cast<double>(level) * dz;
        if (std::abs(tr.z_m[t] - z) > 1e-9 || tr.heading[t] != heading) ++mismatches;
        // (a) Every stay of the model is an up-draw at the top level or a
        // down-draw at the bottom level.
        if (t >= 1 && tr.heading[t] == 0) {
            if (std::abs(tr.z_m[t] - top) < 1e-9 && up) ++stays_top;
            else if (std::abs(tr.z_m[t] - bottom) < 1e-9 && !up) ++stays_bottom;
            else ++stays_elsewhere;
        }
    }
    INFO("stays at the top " << stays_top << ", at the bottom " << stays_bottom);
    CHECK(mismatches == 0);
    CHECK(stays_elsewhere == 0);
    // An independent Python transcription of D6/D7 (report defaults, UAV 4,
    // seed 1, 20 000 steps) counted 492 stays: 215 at the top, 277 at the bottom.
    CHECK(stays_top == 215);
    CHECK(stays_bottom == 277);
}

TEST_CASE("up-move share over 100 000 free steps is p_up (D6)", "[models][trajectory]") {
    for (const double p_up : {0.5, 0.3}) {
        Params p;
        p.trajectory.p_up = p_up;
        const auto tr = uav_trajectory(p, 0, 1, 400000);
        const double dz = 10.0 / 3.6 * 0.4;
        std::size_t free = 0, up = 0;
        for (std::size_t t = 1; t < tr.z_m.size() && free < 100000; ++t) {
            // Free: both moves stay within [100, 150] from z[t-1].
            if (tr.z_m[t - 1] - dz < 100.0 || tr.z_m[t - 1] + dz > 150.0) continue;
            ++free;
            up += tr.heading[t] == 1;
        }
        REQUIRE(free == 100000);
        CHECK_THAT(static_cast<double>(up) / 1e5, WithinRel(p_up, 0.01));
    }
}

TEST_CASE("golden headings for seed 1 (D6, D7)", "[models][trajectory]") {
    // From the golden draws of tests/models/rng.cpp (independent Python
    // transcription): up when u < 0.5; no bound is reached in 16 steps.
    const int expected[4][16] = {
        {0, -1, -1, 1, -1, -1, -1, 1, 1, -1, -1, 1, 1, 1, 1, -1},
        {0, 1, 1, -1, 1, 1, -1, -1, 1, -1, 1, -1, -1, 1, -1, -1},
        {0, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, -1, -1, -1, -1},
        {0, 1, -1, -1, 1, 1, 1, 1, -1, 1, -1, 1, 1, -1, 1, 1},
    };
    const Params p;
    for (std::size_t i = 0; i < 4; ++i) {
        const auto tr = uav_trajectory(p, i, 1, 16);
        for (std::size_t t = 0; t < 16; ++t) CHECK(tr.heading[t] == expected[i][t]);
    }
}

TEST_CASE("one UAV's parameters do not change the others' streams (D7)", "[models][trajectory]") {
    Params base;
    Params changed = base;
    changed.uav.speeds_kmh[2] = 50;
    changed.trajectory.rotation_deg[2] = 45;
    changed.trajectory.center_x_m[2] = 10;
    // And a fifth UAV.
    changed.uav.count = 5;
    for (auto* v : {&changed.uav.speeds_kmh, &changed.trajectory.center_x_m, &changed.trajectory.center_y_m,
                    &changed.trajectory.semi_axis_a_m, &changed.trajectory.semi_axis_b_m,
                    &changed.trajectory.rotation_deg})
        v->push_back(v->front());
    for (std::size_t i : {0u, 1u, 3u}) {
        const auto a = uav_trajectory(base, i, 99, 3000), b = uav_trajectory(changed, i, 99, 3000);
        CHECK(a.z_m == b.z_m);
        CHECK(a.heading == b.heading);
        CHECK(a.x_m == b.x_m);
    }
    // UAV 2 keeps its vertical walk (same stream) though it flies elsewhere.
    CHECK(uav_trajectory(base, 2, 99, 3000).heading == uav_trajectory(changed, 2, 99, 3000).heading);
    // Another seed gives another walk.
    CHECK(uav_trajectory(base, 0, 99, 3000).heading != uav_trajectory(base, 0, 100, 3000).heading);
}

TEST_CASE("a hovering UAV (V = 0) and a fixed height", "[models][trajectory]") {
    Params p;
    p.uav.speeds_kmh[0] = 0;
    p.trajectory.vertical_speed_kmh = 0;
    const auto tr = uav_trajectory(p, 0, 1, 10);
    for (std::size_t t = 0; t < 10; ++t) {
        CHECK(tr.x_m[t] == tr.x_m[0]);
        CHECK(tr.z_m[t] == 125.0);
        CHECK(tr.heading[t] == 0);
    }
    CHECK_THAT(tr.move_energy_j[1], WithinRel(172.77 * 0.4, 1e-12)); // P(0) * 0.4 s
}
