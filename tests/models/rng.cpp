// SPDX-License-Identifier: MIT
#include "models/rng.hpp"

#include <catch2/catch.hpp>

using namespace davn::models;

TEST_CASE("splitmix64 reference output", "[models][rng]") {
    // Vigna's splitmix64.c seeded with 0: first output 0xe220a8397b1dcdaf.
    SplitMix64 sm(0);
    CHECK(sm.next() == 0xe220a8397b1dcdafull);
    CHECK(sm.next() == 0x6e789e6aa1b965f4ull);
    CHECK(sm.next() == 0x06c45d188009454full);
}

TEST_CASE("golden draws of the UAV streams for seed 1", "[models][rng]") {
    // Computed with an independent Python transcription of Vigna's
    // splitmix64.c and xoshiro256starstar.c and the derivation in
    // docs/MODEL.md (D7). Changing any of these values breaks old datasets.
    const std::uint64_t expected[4][3] = {
        {0xd3c0b77ee810f309ull, 0xfd1764a90978782full, 0x3807cd862f84671full},
        {0x3cad9979b584d2f0ull, 0x14e63d1bd93499daull, 0xfad9ef60b12bd9c3ull},
        {0xc44ca7fef541cc56ull, 0x3a16cacf301978aaull, 0xcf39f31ec2fbff5dull},
        {0x624ed0ae23d02df8ull, 0xabfdff29c82f719dull, 0xaf928e1bf4ee315cull},
    };
    const double first_u[4] = {0.8271593746977179, 0.2370239183560614, 0.7667946813064709, 0.3840151238580921};
    for (std::size_t i = 0; i < 4; ++i) {
        auto r = uav_stream(1, i);
        for (std::size_t k = 0; k < 3; ++k) CHECK(r.next() == expected[i][k]);
        auto u = uav_stream(1, i);
        CHECK(u.next_double() == first_u[i]); // exact: (x >> 11) * 2^-53 is exact in double
    }
}

TEST_CASE("uniform draws lie in 0 <= u < 1", "[models][rng]") {
    auto r = uav_stream(42, 3);
    double lo = 1, hi = 0, sum = 0;
    for (int k = 0; k < 100000; ++k) {
        const double u = r.next_double();
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        sum += u;
    }
    CHECK(lo >= 0.0);
    CHECK(hi < 1.0);
    CHECK_THAT(sum / 100000, Catch::WithinAbs(0.5, 0.005)); // mean of U[0,1), 5 sigma = 0.0046
}
