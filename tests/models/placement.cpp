// SPDX-License-Identifier: MIT
// D28-D29 (models/placement.hpp): motion from positions and the policies.
#include "models/energy.hpp"
#include "models/placement.hpp"
#include "models/trajectory.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using namespace davn::models;
using Catch::WithinAbs;
using Catch::WithinRel;

namespace {

UavStates one_uav(double x, double y, double z) {
    UavStates s;
    s.resize(1);
    s.x_m[0] = x;
    s.y_m[0] = y;
    s.z_m[0] = z;
    return s;
}

} // namespace

TEST_CASE("motion from consecutive positions (D28)", "[models][placement]") {
    const Params p;
    auto first = one_uav(0, 0, 125);
    account_motion(nullptr, first, 0.4, p);
    CHECK(first.heading[0] == 0);
    CHECK(first.move_energy_j[0] == 0.0);  // E_move[0] = 0
    // 3-4-5: 5 m in 0.4 s is 12.5 m/s, and 1.111 m up: P(12.5) * 0.4 + 20 N * dz (D17).
    const double dz = 10.0 / 3.6 * 0.4;
    auto up = one_uav(3, 4, 125 + dz);
    account_motion(&first, up, 0.4, p);
    CHECK(up.heading[0] == 1);
    CHECK_THAT(up.move_energy_j[0], WithinRel(propulsion_power_w(12.5, p.energy) * 0.4 + 20.0 * dz, 1e-14));
    auto down = one_uav(3, 4, 125);
    account_motion(&up, down, 0.4, p);
    CHECK(down.heading[0] == -1);
    // Hovering: P(0) = 172.77 W for 0.4 s (D16).
    CHECK_THAT(down.move_energy_j[0], WithinRel(172.77 * 0.4, 1e-12));
}

TEST_CASE("the report policy is the ellipses and walk, bit for bit", "[models][placement]") {
    Params p;
    auto placement = make_placement(p, 7, 300);
    REQUIRE(placement->uavs() == 4);
    std::vector<Trajectory> traj;
    for (std::size_t i = 0; i < 4; ++i) traj.push_back(uav_trajectory(p, i, 7, 300));
    UavStates s;
    for (std::uint64_t t = 0; t < 300; ++t) {
        placement->next(t, {}, {}, s);
        for (std::size_t i = 0; i < 4; ++i) {
            REQUIRE(s.x_m[i] == traj[i].x_m[t]);
            REQUIRE(s.z_m[i] == traj[i].z_m[t]);
            REQUIRE(s.heading[i] == traj[i].heading[t]);
            REQUIRE(s.move_energy_j[i] == traj[i].move_energy_j[t]);
        }
    }
}

TEST_CASE("hover: the ring's quadrants by default, fixed, at z0 (D29)", "[models][placement]") {
    Params p;
    p.trajectory.policy = Policy::hover;
    auto placement = make_placement(p, 1, 10);
    UavStates s;
    placement->next(0, {}, {}, s);
    const double x[] = {637, 0, -637, 0}, y[] = {0, 637, 0, -637};
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK_THAT(s.x_m[i], WithinAbs(x[i], 1e-9));
        CHECK_THAT(s.y_m[i], WithinAbs(y[i], 1e-9));
        CHECK(s.z_m[i] == 125.0);
    }
    placement->next(1, {}, {}, s);
    CHECK(s.heading[0] == 0);
    CHECK_THAT(s.move_energy_j[0], WithinRel(172.77 * 0.4, 1e-12));
    // Given points, any count.
    p.uav.count = 2;
    p.uav.speeds_kmh = {0, 0};
    p.trajectory.hover_x_m = {10, 20};
    p.trajectory.hover_y_m = {-5, 5};
    placement = make_placement(p, 1, 10);
    placement->next(0, {}, {}, s);
    REQUIRE(s.size() == 2);
    CHECK(s.x_m[1] == 20.0);
    CHECK(s.y_m[0] == -5.0);
}

TEST_CASE("random waypoints stay in their box, at their speeds, reproducibly (D29)", "[models][placement]") {
    Params p;
    p.trajectory.policy = Policy::random_waypoint;
    p.trajectory.pause_max_s = 4.0;
    const double vz = 10.0 / 3.6 * 0.4;
    auto a = make_placement(p, 3, 4000), b = make_placement(p, 3, 4000), c = make_placement(p, 4, 4000);
    UavStates sa, sb, sc, before;
    std::size_t moved = 0, paused = 0, differ = 0;
    for (std::uint64_t t = 0; t < 4000; ++t) {
        a->next(t, {}, {}, sa);
        b->next(t, {}, {}, sb);
        c->next(t, {}, {}, sc);
        for (std::size_t i = 0; i < 4; ++i) {
            REQUIRE(sa.x_m[i] == sb.x_m[i]);  // the same seed, the same flight
            REQUIRE(sa.z_m[i] == sb.z_m[i]);
            differ += sa.x_m[i] != sc.x_m[i];
            REQUIRE(std::abs(sa.x_m[i]) <= 700.0);
            REQUIRE(std::abs(sa.y_m[i]) <= 700.0);
            REQUIRE(sa.z_m[i] >= 100.0);
            REQUIRE(sa.z_m[i] <= 150.0);
            if (t > 0) {
                const double step = std::hypot(sa.x_m[i] - before.x_m[i], sa.y_m[i] - before.y_m[i]);
                REQUIRE(step <= p.uav.speeds_kmh[i] / 3.6 * 0.4 * (1 + 1e-12));
                REQUIRE(std::abs(sa.z_m[i] - before.z_m[i]) <= vz * (1 + 1e-12));
                moved += step > 0;
                paused += step == 0 && sa.z_m[i] == before.z_m[i];
            }
        }
        before = sa;
    }
    CHECK(moved > 0);
    CHECK(paused > 0);   // arrivals and their pauses happened
    CHECK(differ > 0);   // another seed, another flight
}

TEST_CASE("greedy moves toward the uncovered vehicles, else holds (D29)", "[models][placement]") {
    Params p;
    p.trajectory.policy = Policy::greedy;
    p.uav.count = 1;
    p.uav.speeds_kmh = {36.0};  // 10 m/s: 4 m per step
    p.trajectory.hover_x_m = {0.0};
    p.trajectory.hover_y_m = {0.0};
    p.uav.range_m = 100.0;
    auto g = make_placement(p, 1, 10);
    UavStates s;
    // Two vehicles far east (centroid (1000, 0)) and one covered at the origin.
    const std::vector<double> vx = {1000.0, 1000.0, 50.0}, vy = {10.0, -10.0, 0.0};
    g->next(0, vx, vy, s);
    CHECK(s.x_m[0] == 0.0);  // no move at t = 0
    g->next(1, vx, vy, s);
    CHECK_THAT(s.x_m[0], WithinAbs(4.0, 1e-12));
    CHECK_THAT(s.y_m[0], WithinAbs(0.0, 1e-12));
    CHECK(s.z_m[0] == 125.0);
    CHECK_THAT(s.move_energy_j[0], WithinRel(propulsion_power_w(10.0, p.energy) * 0.4, 1e-12));
    // Everyone covered: it holds.
    const std::vector<double> near_x = {0.0}, near_y = {0.0};
    g->next(2, near_x, near_y, s);
    CHECK_THAT(s.x_m[0], WithinAbs(4.0, 1e-12));
}
