// SPDX-License-Identifier: MIT
#include "models/energy.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace davn::models;
using Catch::WithinAbs;
using Catch::WithinRel;

namespace {

// Golden-section search for the minimum of f on [lo, hi] (f unimodal there).
template <class F> double argmin(F f, double lo, double hi) {
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = lo, b = hi;
    for (int i = 0; i < 200; ++i) {
        const double c = b - g * (b - a), d = a + g * (b - a);
        if (f(c) < f(d)) b = d;
        else a = c;
    }
    return 0.5 * (a + b);
}

} // namespace

TEST_CASE("propulsion power with the report's constants (D16)", "[models][energy]") {
    const EnergyParams e;
    // P(0) = P0 + P1 = 84.14 + 88.63 = 172.77 W (MODEL-DECISIONS D16)
    CHECK_THAT(propulsion_power_w(0.0, e), WithinRel(172.77, 1e-12));
    // Hand calculations of eq. motionenergy (python3 math):
    CHECK_THAT(propulsion_power_w(5.0 / 3.6, e), WithinRel(170.23700916858408, 1e-12));
    CHECK_THAT(propulsion_power_w(30.0 / 3.6, e), WithinRel(132.49494193762507, 1e-12));
    CHECK_THAT(propulsion_power_w(10.0, e), WithinRel(130.40285344038787, 1e-12));
}

TEST_CASE("propulsion power against Zeng, Xu, Zhang 2019", "[models][energy]") {
    EnergyParams e;
    e.p0_w = 79.86; // their Table I
    const auto P = [&](double v) { return propulsion_power_w(v, e); };
    // Their hover power P0 + Pi = 168.49 W
    CHECK_THAT(P(0.0), WithinRel(168.49, 1e-12));
    // Their Fig. 3: minimum-power speed about 10.2 m/s; maximum-range speed
    // (minimum energy per metre, P(V)/V) about 18.3 m/s.
    CHECK_THAT(argmin(P, 1.0, 30.0), WithinAbs(10.2, 0.1));
    CHECK_THAT(argmin([&](double v) { return P(v) / v; }, 1.0, 40.0), WithinAbs(18.3, 0.1));
}

TEST_CASE("message and move energy (D14, D17)", "[models][energy]") {
    const EnergyParams e;
    // D14: 4096 bit at 1.2428e9 bit/s (3.2958e-6 s) with 0.28 W: 9.228e-7 J (hand calculation)
    CHECK_THAT(message_energy_j(4096.0 / 1242788433.7935147, 0.28), WithinRel(9.228280283388528e-07, 1e-12));
    // D17: level step = P(v) * 0.4 s; a climb of 1.111 m adds 20 N * 1.111 m; descent adds nothing.
    const double v = 20.0 / 3.6, dz = 10.0 / 3.6 * 0.4;
    CHECK_THAT(move_energy_j(v, 125.0, 125.0, 0.4, e, 20.0), WithinRel(propulsion_power_w(v, e) * 0.4, 1e-15));
    CHECK_THAT(move_energy_j(v, 125.0, 125.0 + dz, 0.4, e, 20.0),
               WithinRel(propulsion_power_w(v, e) * 0.4 + 20.0 * dz, 1e-12));
    CHECK_THAT(move_energy_j(v, 125.0, 125.0 - dz, 0.4, e, 20.0), WithinRel(propulsion_power_w(v, e) * 0.4, 1e-15));
    // W_uav = 0 reproduces the report (no climb term).
    CHECK_THAT(move_energy_j(v, 125.0, 125.0 + dz, 0.4, e, 0.0), WithinRel(propulsion_power_w(v, e) * 0.4, 1e-15));
    // V = 0: a hovering UAV spends P(0) * 0.4 s = 69.108 J per step.
    CHECK_THAT(move_energy_j(0.0, 125.0, 125.0, 0.4, e, 20.0), WithinRel(172.77 * 0.4, 1e-12));
}

TEST_CASE("mean energy terms (D18)", "[models][energy]") {
    // Two served vehicles spending 1e-6 and 3e-6 J: mean 2e-6 J.
    CHECK_THAT(d2v_energy_mean_j(4e-6, 2), WithinRel(2e-6, 1e-15));
    CHECK_THAT(mean_energy_j(2e-6, 5e-6, 50.0), WithinRel(2e-6 + 5e-6 + 50.0, 1e-15));
    // No served vehicle: the first term is 0, not NaN.
    CHECK(d2v_energy_mean_j(0.0, 0) == 0.0);
    CHECK_THAT(mean_energy_j(d2v_energy_mean_j(0.0, 0), 5e-6, 50.0), WithinRel(5e-6 + 50.0, 1e-15));
}
