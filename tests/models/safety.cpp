// SPDX-License-Identifier: MIT
#include "common/error.hpp"
#include "models/safety.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace davn::models;
using Catch::WithinRel;

TEST_CASE("risky: leader within 100 m and TTC < 3 s (D24)", "[models][safety]") {
    const SafetyParams s;
    struct Row { double v, gap, vl; bool has; bool risky; const char* why; };
    const Row rows[] = {
        {30, 50, 10, true, true, "TTC 50 / 20 = 2.5 s"},
        {30, 70, 10, true, false, "TTC 3.5 s"},
        {30, 60, 10, true, false, "TTC exactly 3 s is not < 3"},
        {30, 10, 30, true, false, "same speed"},
        {20, 10, 30, true, false, "leader faster"},
        {60, 101, 10, true, false, "leader beyond 100 m"},
        {30, 50, 10, false, false, "no leader"},
        {30, -1, -1, true, false, "SUMO's no-leader gap -1"},
    };
    for (const auto& r : rows) {
        INFO(r.why);
        CHECK(is_risky(r.v, r.gap, r.vl, r.has, s) == r.risky);
    }
}

TEST_CASE("episodes and blocking across steps (D25, D26)", "[models][safety]") {
    const SafetyParams s;
    SafetyState st;
    // Vehicle 0 (ordinary) is followed by 1 (emergency); vehicle 2 follows 0 closely and fast.
    std::vector<double> rt(3), bt(3);
    auto run = [&](std::int64_t step, std::vector<std::uint32_t> id, std::vector<double> v,
                   std::vector<std::int64_t> leader, std::vector<double> gap, std::vector<double> vl,
                   std::vector<std::uint8_t> em) {
        rt.assign(id.size(), -1);
        bt.assign(id.size(), -1);
        safety_step(step, SafetyInput{id, v, leader, gap, vl, em}, s, 0.4, st, rt, bt);
    };
    // Step 0: emergency 1 is 20 m behind 0 -> 0 blocking; 2 is 40 m behind 0 closing at 20 m/s -> risky.
    run(0, {0, 1, 2}, {20, 25, 40}, {-1, 0, 0}, {-1, 20, 40}, {-1, 20, 20}, {0, 1, 0});
    CHECK_THAT(bt[0], WithinRel(0.4, 1e-15)); // one step * 0.4 s
    CHECK(bt[1] == 0.0);
    CHECK(bt[2] == 0.0);
    CHECK_THAT(rt[2], WithinRel(0.4, 1e-15));
    CHECK(rt[0] == 0.0);
    // Step 1: same states, rows in another order -> episodes of 2 steps.
    run(1, {2, 0, 1}, {40, 20, 25}, {0, -1, 0}, {30, -1, 22}, {20, -1, 20}, {0, 0, 1});
    CHECK_THAT(rt[0], WithinRel(0.8, 1e-15));
    CHECK_THAT(bt[1], WithinRel(0.8, 1e-15));
    // Step 2: the emergency vehicle drops back to 30 m (> 25): blocking ends.
    // Vehicle 2 is absent.
    run(2, {0, 1}, {20, 25}, {-1, 0}, {-1, 30}, {-1, 20}, {0, 1});
    CHECK(bt[0] == 0.0);
    // Step 3: vehicle 2 returns, risky again: a new episode (it was missing at step 2).
    run(3, {0, 1, 2}, {20, 25, 40}, {-1, 0, 0}, {-1, 24, 30}, {-1, 20, 20}, {0, 1, 0});
    CHECK_THAT(rt[2], WithinRel(0.4, 1e-15));
    CHECK_THAT(bt[0], WithinRel(0.4, 1e-15)); // 24 m: blocking again, new episode
    // Step 5 (step 4 skipped for everyone): every episode restarts.
    run(5, {0, 1, 2}, {20, 25, 40}, {-1, 0, 0}, {-1, 24, 30}, {-1, 20, 20}, {0, 1, 0});
    CHECK_THAT(rt[2], WithinRel(0.4, 1e-15));
    CHECK_THAT(bt[0], WithinRel(0.4, 1e-15));
    // Step 6: continues.
    run(6, {0, 1, 2}, {20, 25, 40}, {-1, 0, 0}, {-1, 25, 30}, {-1, 20, 20}, {0, 1, 0});
    CHECK_THAT(rt[2], WithinRel(0.8, 1e-15));
    CHECK_THAT(bt[0], WithinRel(0.8, 1e-15)); // 25 m is within the 25 m reach
}

TEST_CASE("a leader that is not itself in the step's rows", "[models][safety]") {
    const SafetyParams s;
    SafetyState st;
    std::vector<std::uint32_t> id = {7};
    std::vector<double> v = {30}, gap = {10}, vl = {10}, rt(1), bt(1);
    std::vector<std::int64_t> leader = {1000};
    std::vector<std::uint8_t> em = {1};
    std::vector<std::uint8_t> risky(1), blocking(1);
    safety_step(0, SafetyInput{id, v, leader, gap, vl, em}, s, 0.4, st, rt, bt, risky, blocking);
    CHECK(risky[0] == 1); // an emergency vehicle can itself be risky
    CHECK(blocking[0] == 0);
    CHECK(st.last_step.size() > 1000); // the state grew to hold the leader
}

TEST_CASE("safety step refuses columns of different lengths", "[models][safety]") {
    SafetyState st;
    std::vector<std::uint32_t> id = {0, 1};
    std::vector<double> v = {30, 30}, gap = {10}, vl = {10, 10}, rt(2), bt(2);
    std::vector<std::int64_t> leader = {-1, -1};
    std::vector<std::uint8_t> em = {0, 0};
    CHECK_THROWS_MATCHES(safety_step(0, SafetyInput{id, v, leader, gap, vl, em}, SafetyParams{}, 0.4, st, rt, bt),
                         davn::Error,
                         Catch::Message("cannot evaluate safety step: 'leader_gap_m' has 1 entries, expected 2"));
}
