// SPDX-License-Identifier: MIT
// Every path of the step kernel (the reference and the lanes on each
// instruction set this CPU has) gives the same bits, for every output of
// evaluate_step and evaluate_links. The reference is the kernel the datasets
// of model version 2 were made with; tests/models/step.cpp checks it against
// the equations.
#include "models/rng.hpp"
#include "models/step.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace davn::models;

namespace {

struct Case {
    std::vector<double> vx, vy, ux, uy, uz, move, risky, blocking;
    StepInput input() const { return {vx, vy, ux, uy, uz, move, risky, blocking}; }
};

// Vehicles anywhere in a 2.8 km square (in and out of every range, some
// exactly below a UAV), UAVs between 50 and 300 m up.
Case random_case(Xoshiro256ss& rng, std::size_t n, std::size_t uavs) {
    Case c;
    for (std::size_t i = 0; i < uavs; ++i) {
        c.ux.push_back(-1200.0 + 2400.0 * rng.next_double());
        c.uy.push_back(-1200.0 + 2400.0 * rng.next_double());
        c.uz.push_back(50.0 + 250.0 * rng.next_double());
        c.move.push_back(60.0 * rng.next_double());
    }
    for (std::size_t j = 0; j < n; ++j) {
        if (j % 97 == 3) {  // straight below UAV 0: d_hor = 0, elevation 90 degrees
            c.vx.push_back(c.ux[0]);
            c.vy.push_back(c.uy[0]);
        } else {
            c.vx.push_back(-1400.0 + 2800.0 * rng.next_double());
            c.vy.push_back(-1400.0 + 2800.0 * rng.next_double());
        }
        c.risky.push_back(std::floor(10 * rng.next_double()) * 0.4);
        c.blocking.push_back(std::floor(3 * rng.next_double()) * 0.4);
    }
    return c;
}

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void check_step(const Params& p, const Case& c, Isa isa, StepResult& ref, StepResult& out) {
    evaluate_step(p, c.input(), ref, Isa::reference);
    evaluate_step(p, c.input(), out, isa);
    INFO("path " << isa_name(isa) << ", " << c.vx.size() << " vehicles, " << c.ux.size() << " UAVs");
    CHECK(out.serving == ref.serving);
    CHECK(out.uncovered == ref.uncovered);
    CHECK(out.vehicles == ref.vehicles);
    CHECK(out.in_range == ref.in_range);
    CHECK(out.unstable == ref.unstable);
#define DAVN_SAME(field) CHECK(same_bits(out.field, ref.field))
    DAVN_SAME(sinr);
    DAVN_SAME(rate_bps);
    DAVN_SAME(d2v_energy_j);
    DAVN_SAME(delay1_s);
    DAVN_SAME(delay2_s);
    DAVN_SAME(delay_s);
    DAVN_SAME(miss);
    DAVN_SAME(mean_delay_s);
    DAVN_SAME(mean_delay1_s);
    DAVN_SAME(mean_delay2_s);
    DAVN_SAME(miss_share);
    DAVN_SAME(d2v_energy_mean_j);
    DAVN_SAME(d2v_energy_sum_j);
    DAVN_SAME(d2d_energy_sum_j);
    DAVN_SAME(mean_energy_j);
    DAVN_SAME(sojourn1_s);
    DAVN_SAME(sojourn2_s);
    DAVN_SAME(load);
    DAVN_SAME(mean_risky_time_s);
    DAVN_SAME(mean_blocking_time_s);
#undef DAVN_SAME
}

} // namespace

TEST_CASE("the kernel's paths: this CPU's list", "[models][step][isa]") {
    const auto paths = supported_isas();
    REQUIRE(paths.size() >= 2);
    CHECK(paths[0] == Isa::reference);
    CHECK(paths[1] == Isa::baseline);
    // The default is the fastest the CPU has, unless DAVN_ISA names one.
    const char* forced = std::getenv("DAVN_ISA");
    if (forced != nullptr && *forced != '\0') CHECK(isa_name(active_isa()) == forced);
    else CHECK(active_isa() == (paths.back() == Isa::baseline ? Isa::reference : paths.back()));
#if defined(__x86_64__)
    // Whether this CPU has the wide paths, from the kernel's own view of it.
    const bool avx512 = __builtin_cpu_supports("avx512f"), avx2 = __builtin_cpu_supports("avx2");
    CHECK((std::find(paths.begin(), paths.end(), Isa::avx512) != paths.end()) == avx512);
    CHECK((std::find(paths.begin(), paths.end(), Isa::avx2) != paths.end()) == avx2);
    WARN("step kernel paths on this CPU: " << [&] {
        std::string s;
        for (Isa i : paths) s += std::string(isa_name(i)) + " ";
        return s;
    }());
#endif
}

TEST_CASE("every path of evaluate_step gives the reference's bits", "[models][step][isa]") {
    auto rng = uav_stream(31337, 2);
    StepResult ref, out;  // reused across sizes, as the replay does
    for (Isa isa : supported_isas()) {
        if (isa == Isa::reference) continue;
        SECTION(std::string(isa_name(isa))) {
            Params p;
            // Sizes around every lane width and block (2, 4, 8, 16), growing and shrinking.
            for (std::size_t n : {0u, 1u, 2u, 3u, 5u, 7u, 8u, 9u, 15u, 16u, 17u, 31u, 33u, 300u, 64u, 1001u, 12u})
                check_step(p, random_case(rng, n, 4), isa, ref, out);
            for (std::size_t u : {1u, 2u, 3u, 5u, 8u, 9u, 17u, 64u}) {
                p.uav.count = static_cast<int>(u);
                check_step(p, random_case(rng, 250, u), isa, ref, out);
            }
            p = Params{};
            p.channel.interference = Interference::none;
            p.queue.discipline = QueueDiscipline::nonpreemptive;
            check_step(p, random_case(rng, 200, 4), isa, ref, out);
            p = Params{};
            p.queue.service = ServiceModel::rate;
            p.uav.range_m = 2000;  // everyone in range: loaded and unstable queues (+inf delays)
            check_step(p, random_case(rng, 600, 4), isa, ref, out);
            p = Params{};
            p.delay.deadline_s = 1.3e-6;  // near the delays: the miss shares take values between 0 and 1
            check_step(p, random_case(rng, 300, 4), isa, ref, out);
            p = Params{};
            p.queue.state_rate_per_vehicle_hz = 0.0;  // one class without arrivals
            check_step(p, random_case(rng, 100, 3), isa, ref, out);
        }
    }
}

TEST_CASE("every path of evaluate_links gives the reference's bits", "[models][step][isa]") {
    auto rng = uav_stream(4242, 3);
    LinkResult ref, out;
    const Params p;
    for (Isa isa : supported_isas()) {
        if (isa == Isa::reference) continue;
        for (std::size_t n : {1u, 9u, 300u}) {
            const auto c = random_case(rng, n, 4);
            evaluate_links(p, c.input(), ref, Isa::reference);
            evaluate_links(p, c.input(), out, isa);
            INFO("path " << isa_name(isa) << ", " << n << " vehicles");
            CHECK(out.serving == ref.serving);
            CHECK(out.vehicles == ref.vehicles);
            CHECK(out.in_range == ref.in_range);
            CHECK(same_bits(out.sinr, ref.sinr));
            CHECK(same_bits(out.rate_bps, ref.rate_bps));
            CHECK(same_bits(out.d2v_energy_j, ref.d2v_energy_j));
            CHECK(same_bits(out.delay1_s, ref.delay1_s));
            CHECK(same_bits(out.delay2_s, ref.delay2_s));
        }
    }
}
