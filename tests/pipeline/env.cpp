// SPDX-License-Identifier: MIT
// The control environment (pipeline/env.hpp) against the replay of the same
// trace, and its D30 rules (clipping, heights, reward, episodes) by hand.
#include "common/error.hpp"
#include "formats/dataset.hpp"
#include "pipeline/env.hpp"
#include "pipeline/replay.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace fs = std::filesystem;
using davn::pipeline::Config;
using davn::pipeline::Environment;
using davn::pipeline::EnvOptions;
using davn::test::TempDir;

namespace {

EnvOptions episodes_of(std::uint64_t steps) {
    EnvOptions o;
    o.episode_steps = steps;
    return o;
}

// The ring-small fixture (150 steps, 40 vehicles, leader attributes) as a trace.
const fs::path& small_trace() {
    static TempDir dir("davn-env");
    static const fs::path trace = [] {
        const auto path = dir / "small.h5";
        const auto r = davn::test::run_davn(
            {"ingest", (davn::test::source_dir() / "data/fixtures/ring-small").string(), "-o", path.string()});
        REQUIRE(r.status == 0);
        return path;
    }();
    return trace;
}

Config hover_config() {
    Config c;
    davn::pipeline::apply_override(c, "trajectory.policy=hover");
    davn::pipeline::validate(c);
    return c;
}

// Equal, NaN equal to NaN: the environment and the replay run the same
// kernel on the same inputs, so their doubles are identical.
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

} // namespace

TEST_CASE("env: hovering UAVs observe exactly what the hover replay stores", "[env]") {
    TempDir dir("davn-env-replay");
    davn::pipeline::ReplayOptions ro;
    ro.trace = small_trace();
    ro.output = dir / "hover.h5";
    ro.config = hover_config();
    ro.progress = false;
    davn::pipeline::replay(ro);
    const auto data = davn::formats::DatasetReader(ro.output).read();
    const std::size_t U = 4, F = davn::formats::feature_count;

    // Hover points do not move, so a zero command follows the policy, and the
    // D28 motion of both is P(0) * step_s per step.
    Environment env(small_trace(), hover_config(), episodes_of(200));
    const std::vector<double> hold(U * 3, 0.0);
    for (const std::uint64_t start : {0u, 37u}) {
        env.reset(start);
        for (std::uint64_t t = start; t < env.trace_steps(); ++t) {
            if (t > start) env.step(hold);
            REQUIRE(env.step_index() == t);
            const auto obs = env.observation();
            for (std::size_t k = 0; k < U * F; ++k) {
                INFO("step " << t << " value " << k);
                REQUIRE(same(obs[k], data.observations.at(t * U * F + k)));
            }
            REQUIRE(env.collisions() == data.collisions.at(t));
            REQUIRE(env.time_s() == data.time.at(t));
            REQUIRE(env.vehicles() == static_cast<std::uint32_t>(data.vehicles.at(t)));
            const auto& r = env.result();
            for (std::size_t i = 0; i < U; ++i) {
                REQUIRE(same(r.move_energy_j[i], data.energy_move.at(t * U + i)));
                REQUIRE(same(r.mean_delay1_s[i], data.delay_safety_mean.at(t * U + i)));
                REQUIRE(same(r.sojourn2_s[i], data.queue_sojourn_state.at(t * U + i)));
                REQUIRE(r.in_range[i] == static_cast<std::uint32_t>(data.vehicles_in_range.at(t * U + i)));
            }
        }
        REQUIRE(env.truncated());  // the trace's last step ends the episode
    }
}

TEST_CASE("env: commands are clipped to each UAV's speeds and heights to [z_min, z_max]", "[env]") {
    Environment env(small_trace(), hover_config(), EnvOptions{});
    // UAV 1 at (0, 0, 149.5); the others where they stand.
    std::vector<double> start{0.0, 0.0, 149.5, 637.0, 0.0, 125.0, 0.0, 637.0, 125.0, -637.0, 0.0, 125.0};
    env.reset(10, start);
    REQUIRE(env.uav_states().heading[0] == 0);
    REQUIRE(env.uav_states().move_energy_j[0] == 0.0);  // as at a trajectory's first step (D28)

    // UAV 1 flies at 5 km/h (report D5), UAV 2 at 10 km/h: 100 m/s east becomes
    // 5/3.6 m/s, i.e. 0.5556 m per 0.4 s step; vz = 10 km/h = 1.111 m per step,
    // which from 149.5 m stops at z_max = 150 m.
    std::vector<double> cmd(12, 0.0);
    cmd[0] = 100.0;
    cmd[2] = 100.0;
    cmd[3] = 1.0;  // UAV 2: 1 m/s < 10/3.6 m/s, kept
    cmd[5] = -1.0; // 1 m/s down < 10/3.6 m/s, kept
    env.step(cmd);
    const auto& u = env.uav_states();
    CHECK(u.x_m[0] == Approx(5.0 / 3.6 * 0.4).epsilon(1e-15));
    CHECK(u.y_m[0] == 0.0);
    CHECK(u.z_m[0] == 150.0);
    CHECK(u.heading[0] == 1);
    CHECK(u.x_m[1] == Approx(637.4).epsilon(1e-15));
    CHECK(u.z_m[1] == Approx(124.6).epsilon(1e-15));
    CHECK(u.heading[1] == -1);
    CHECK(env.clipped()[0] == 1);
    CHECK(env.clipped()[1] == 0);
    CHECK(env.clipped()[2] == 0);

    // A diagonal command keeps its direction: (30, 40) m/s scaled to 5/3.6 m/s.
    std::fill(cmd.begin(), cmd.end(), 0.0);
    cmd[0] = 30.0;
    cmd[1] = 40.0;
    const double x0 = u.x_m[0], y0 = u.y_m[0];
    env.step(cmd);
    CHECK(u.x_m[0] - x0 == Approx(0.6 * 5.0 / 3.6 * 0.4).epsilon(1e-12));
    CHECK(u.y_m[0] - y0 == Approx(0.8 * 5.0 / 3.6 * 0.4).epsilon(1e-12));
}

TEST_CASE("env: the reward is the D30 sum of coverage shares and energy ratios", "[env]") {
    EnvOptions o;
    o.reward.coverage = 2.0;
    o.reward.energy = 0.5;
    Environment env(small_trace(), Config{}, o);
    // E_ref = P(0) * 0.4 s = (p0 + p1) * 0.4 s = (84.14 + 88.63) * 0.4 = 69.108 J (D16, report values).
    CHECK(env.reference_energy_j() == Approx(69.108).epsilon(1e-12));
    env.reset(5);
    const std::vector<double> cmd{1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0};
    for (int k = 0; k < 20; ++k) {
        env.step(cmd);
        const auto obs = env.observation();
        const auto F = davn::formats::feature_count;
        double expected = 0.0;
        for (std::size_t i = 0; i < env.uavs(); ++i) {
            const double served = obs[i * F + 4], energy = obs[i * F + 6];  // "vehicles", "mean_energy"
            expected += 2.0 * served / env.vehicles() - 0.5 * energy / 69.108;
        }
        REQUIRE(env.vehicles() == 40);
        REQUIRE(env.reward() == Approx(expected).epsilon(1e-12));
    }
}

TEST_CASE("env: episodes start at a seeded step and end after episode_steps", "[env]") {
    Environment env(small_trace(), Config{}, episodes_of(50));
    // 150 steps: starts 0 .. 99 leave 50 steps after the start.
    // The starts of seeds 0 .. 39: min(99, floor(100 u)) with u the first
    // draw of xoshiro256** seeded with splitmix64_mix(seed) (D30), from an
    // independent transcription (Python) of docs/MODEL.md's D7 derivation.
    const std::vector<std::uint64_t> expected{60, 98, 60, 11, 53, 24, 39, 32, 88, 2,  61, 90, 69, 51,
                                              3,  3,  91, 94, 58, 30, 87, 65, 35, 10, 6,  32, 49, 58,
                                              36, 25, 10, 35, 15, 7,  71, 77, 77, 4,  30, 18};
    std::vector<std::uint64_t> starts;
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        starts.push_back(env.start_for_seed(seed));
    }
    CHECK(starts == expected);

    env.reset(env.start_for_seed(7));
    const std::vector<double> hold(12, 0.0);
    for (int k = 0; k < 50; ++k) {
        REQUIRE_FALSE(env.truncated());
        env.step(hold);
    }
    CHECK(env.truncated());
    CHECK(env.episode_step() == 50);
    CHECK_THROWS_AS(env.step(hold), davn::UsageError);
    env.reset(99);
    CHECK_FALSE(env.truncated());

    // A trace shorter than an episode has one start, its first step.
    Environment whole(small_trace(), Config{}, episodes_of(1000));
    CHECK(whole.start_for_seed(3) == 0);
    CHECK_THROWS_AS(whole.reset(149), davn::UsageError);  // the last step leaves no step
}

TEST_CASE("env: bad commands and positions are refused with what is wrong", "[env]") {
    Environment env(small_trace(), Config{}, EnvOptions{});
    CHECK_THROWS_WITH(env.step(std::vector<double>(12, 0.0)), Catch::Contains("reset()"));
    env.reset(0);
    CHECK_THROWS_WITH(env.step(std::vector<double>(11, 0.0)), Catch::Contains("11 values given, 4 UAVs need 12"));
    std::vector<double> cmd(12, 1.0);
    cmd[4] = std::nan("");
    const auto x = env.uav_states().x_m;
    CHECK_THROWS_WITH(env.step(cmd), Catch::Contains("UAV 2") && Catch::Contains("not finite"));
    // Refused, the step changed nothing: not UAV 1 before the bad command either.
    CHECK(env.uav_states().x_m == x);
    CHECK(env.step_index() == 0);
    CHECK(env.episode_step() == 0);
    std::vector<double> low{0, 0, 50, 0, 0, 125, 0, 0, 125, 0, 0, 125};
    CHECK_THROWS_WITH(env.reset(0, low), Catch::Contains("UAV 1") && Catch::Contains("[100, 150]"));
}

TEST_CASE("env: the density grid counts every vehicle of the step once", "[env]") {
    EnvOptions o;
    o.density_grid = 8;
    Environment env(small_trace(), Config{}, o);
    env.reset(3);
    const auto g = env.density();
    REQUIRE(g.size() == 64);
    double total = 0.0;
    for (const double c : g) total += c;
    CHECK(total == 40.0);
    // The ring's centre cells (rows and columns 3 and 4 of 8, |x|, |y| < 159.25 m) are empty.
    CHECK(g[3 * 8 + 3] + g[3 * 8 + 4] + g[4 * 8 + 3] + g[4 * 8 + 4] == 0.0);
}

TEST_CASE("env: the density grid spans the road's area, or the box given", "[env]") {
    EnvOptions o;
    o.density_grid = 2;
    // The ring's network boundary bounds the edges' centre lines (radius 637
    // m); the outer lane's vehicles, beyond it, count in the border cells.
    Environment env(small_trace(), Config{}, o);
    CHECK(env.density_area() == davn::Area{-637.0, -637.0, 637.0, 637.0});
    CHECK(env.density_counts_outside());
    env.reset(3);
    CHECK(env.density()[0] + env.density()[1] + env.density()[2] + env.density()[3] == 40.0);
    // A given box counts the vehicles inside it only: here the half with x >= 0.
    o.density_area = davn::Area{0.0, -700.0, 700.0, 700.0};
    Environment half(small_trace(), Config{}, o);
    CHECK(half.density_area() == *o.density_area);
    CHECK_FALSE(half.density_counts_outside());
    half.reset(3);
    const auto x = half.vehicle_x();
    const auto east = std::count_if(x.begin(), x.end(), [](double v) { return v >= 0.0; });
    const auto g = half.density();
    CHECK(g[0] + g[1] + g[2] + g[3] == static_cast<double>(east));
    CHECK(east > 0);
    CHECK(east < 40);
    o.density_area = davn::Area{0.0, 0.0, 0.0, 10.0};
    CHECK_THROWS_WITH(Environment(small_trace(), Config{}, o), Catch::Contains("x_min < x_max"));
}
