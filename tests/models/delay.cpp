// SPDX-License-Identifier: MIT
// D22-D23 (models/delay.hpp), the definitions the step kernel evaluates.
#include "models/delay.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace davn::models;
using Catch::WithinRel;

TEST_CASE("request delay (D22)", "[models][delay]") {
    const auto k = channel_constants(Params{});
    // 300 m at 1e9 bit/s, 4096-bit request, 1 us sojourn, 4096-bit answer:
    // 2 * 300 / 3e8 + 2 * 4096 / 1e9 + 1e-6 = 2e-6 + 8.192e-6 + 1e-6 (hand calculation)
    const double prop = propagation_s(300.0, k);
    CHECK_THAT(prop, WithinRel(1e-6, 1e-15));
    const double tx = transmission_s(4096.0, 1e9);
    CHECK_THAT(request_delay_s(prop, tx, 1e-6, tx), WithinRel(11.192e-6, 1e-12));
}

TEST_CASE("arrival weighting and deadline (D23)", "[models][delay]") {
    // The report's rates per served vehicle: lambda1 = 0.2, lambda2 = 2.5 (D19).
    const double w1 = 2 * 150.0 / 3e8 + 8192.0 / 1e9 + 1e-6, w2 = 2 * 150.0 / 3e8 + 4352.0 / 1e9 + 2e-6;
    CHECK_THAT(arrival_weighted_mean(w1, w2, 0.2, 2.5), WithinRel((0.2 * w1 + 2.5 * w2) / 2.7, 1e-15));
    CHECK(deadline_miss_share(w1, w2, 0.2, 2.5, 0.2) == 0.0);
    // Deadline between the two classes: only class 1 misses -> share 0.2 / 2.7.
    CHECK_THAT(deadline_miss_share(w1, w2, 0.2, 2.5, 0.5 * (w1 + w2)), WithinRel(0.2 / 2.7, 1e-15));
    // Unstable queue: infinite delays, every request misses.
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(std::isinf(arrival_weighted_mean(inf, inf, 0.2, 2.5)));
    CHECK(deadline_miss_share(inf, inf, 0.2, 2.5, 0.2) == 1.0);
    // No class-1 arrivals: class 1 gets no weight (and no 0 * inf).
    CHECK(arrival_weighted_mean(inf, w2, 0.0, 2.5) == (2.5 * w2) / 2.5);
    CHECK(std::isinf(arrival_weighted_mean(w1, inf, 0.0, 2.5)));
    CHECK_FALSE(std::isnan(arrival_weighted_mean(w1, inf, 0.0, 2.5)));
}
