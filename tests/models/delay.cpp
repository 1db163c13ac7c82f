// SPDX-License-Identifier: MIT
#include "models/delay.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace davn::models;
using Catch::WithinRel;

TEST_CASE("request delay (D22)", "[models][delay]") {
    // 300 m at 1e9 bit/s, 4096-bit request, 1 us sojourn, 4096-bit answer:
    // 2 * 300 / 3e8 + 2 * 4096 / 1e9 + 1e-6 = 2e-6 + 8.192e-6 + 1e-6 (hand calculation)
    CHECK_THAT(request_delay_s(300.0, 1e9, 4096.0, 1e-6, 4096.0, 3e8), WithinRel(11.192e-6, 1e-12));
}

TEST_CASE("per-vehicle delay, weighting and deadline (D22, D23)", "[models][delay]") {
    Params p;
    Sojourn s;
    s.s1_s = 1e-6;
    s.s2_s = 2e-6;
    const double d = 150.0, c = 1e9;
    const auto v = vehicle_delay(d, c, s, p);
    // W1 = 2 d/c + (4096 + 4096)/C + S1; W2 = 2 d/c + (256 + 4096)/C + S2 (D22)
    const double w1 = 2 * 150.0 / 3e8 + 8192.0 / 1e9 + 1e-6, w2 = 2 * 150.0 / 3e8 + 4352.0 / 1e9 + 2e-6;
    CHECK_THAT(v.w1_s, WithinRel(w1, 1e-12));
    CHECK_THAT(v.w2_s, WithinRel(w2, 1e-12));
    // D23: (0.2 W1 + 2.5 W2) / 2.7
    CHECK_THAT(v.mean_s, WithinRel((0.2 * w1 + 2.5 * w2) / 2.7, 1e-12));
    CHECK(v.miss == 0.0);

    // Deadline between the two classes: only class 1 misses -> share 0.2 / 2.7.
    p.delay.deadline_s = 0.5 * (w1 + w2);
    CHECK_THAT(vehicle_delay(d, c, s, p).miss, WithinRel(0.2 / 2.7, 1e-15));

    // Unstable queue: infinite delays, every request misses.
    s.s1_s = s.s2_s = std::numeric_limits<double>::infinity();
    const auto u = vehicle_delay(d, c, s, p);
    CHECK(std::isinf(u.mean_s));
    CHECK(u.miss == 1.0);

    // No class-1 arrivals: class 1 gets no weight (and no 0 * inf).
    p.queue.safety_rate_per_vehicle_hz = 0.0;
    const auto only2 = vehicle_delay(d, c, s, p);
    CHECK(std::isinf(only2.mean_s));
    CHECK_FALSE(std::isnan(only2.mean_s));
}
