// SPDX-License-Identifier: MIT
// davn replay end to end through the CLI: a small FCD written here is
// ingested and replayed, so each case controls exactly what the trace holds.
#include "common/process.hpp"
#include "common/sha256.hpp"
#include "pipeline/replay.hpp"
#include "pipeline/traffic.hpp"
#include "formats/dataset.hpp"
#include "formats/hash.hpp"
#include "formats/trace.hpp"
#include "pipeline/validate.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <csignal>
#include <unistd.h>
#include <chrono>
#include <numeric>
#include <cmath>
#include <thread>

namespace fs = std::filesystem;
using davn::test::run_davn;
using davn::test::TempDir;

namespace {

constexpr double pi = 3.14159265358979323846;

struct FcdShape {
    int steps = 50;
    int vehicles = 30;
    double step_s = 0.4;
    bool leaders = true;
};

// Vehicles evenly spread on the ring (radius 637 m), driving at 25 m/s, each
// following the one ahead; vehicle 0 is an ambulance.
std::string make_fcd(const FcdShape& s) {
    std::string xml = "<?xml version=\"1.0\"?>\n<fcd-export>\n";
    for (int t = 0; t < s.steps; ++t) {
        xml += fmt::format("  <timestep time=\"{:.2f}\">\n", t * s.step_s);
        for (int v = 0; v < s.vehicles; ++v) {
            const double a = 2 * pi * v / s.vehicles + 25.0 * t * s.step_s / 637.0;
            const int leader = (v + 1) % s.vehicles;
            xml += fmt::format(R"(    <vehicle id="v{}" x="{:.2f}" y="{:.2f}" angle="90.00" type="{}" speed="{:.2f}" pos="1.00" lane="e_0" slope="0.00")",
                               v, 637 * std::cos(a), 637 * std::sin(a), v == 0 ? "ambulance" : "car", v == 1 ? 30.0 : 25.0);
            if (s.leaders) {
                xml += fmt::format(R"( leaderID="v{}" leaderSpeed="25.00" leaderGap="{:.2f}")", leader,
                                   v == 1 ? 10.0 : 2 * pi * 637 / s.vehicles - 5);
            }
            xml += "/>\n";
        }
        xml += "  </timestep>\n";
    }
    return xml + "</fcd-export>\n";
}

// A collision of v1 into v2 logged on steps 10 and 11 (one event), and again at 20 (a second).
std::string make_collisions() {
    std::string xml = "<?xml version=\"1.0\"?>\n<collisions>\n";
    for (double t : {4.0, 4.4, 8.0}) {
        xml += fmt::format(R"(  <collision time="{:.2f}" type="collision" lane="e_0" pos="10.0" collider="v1" victim="v2" colliderType="car" victimType="car" colliderSpeed="30.0" victimSpeed="25.0"/>)", t);
        xml += "\n";
    }
    return xml + "</collisions>\n";
}

fs::path make_trace(const TempDir& dir, const FcdShape& shape, const std::string& name = "trace.h5") {
    davn::test::write_file(dir / "fcd.xml", make_fcd(shape));
    davn::test::write_file(dir / "collisions.xml", make_collisions());
    const auto trace = dir / name;
    const auto r = run_davn({"ingest", (dir / "fcd.xml").string(), "--collisions", (dir / "collisions.xml").string(),
                             "--emergency-type", "ambulance", "-o", trace.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    return trace;
}

} // namespace

TEST_CASE("collision events: a pair logged on consecutive steps is one event", "[pipeline][replay]") {
    // Rows in time order: (1,2) at 3, 4, 5 is one event; (1,2) again at 7 is a new one;
    // (3,4) at 4 and (2,1) at 4 are other pairs; a row with no step (-1) is left out.
    const std::vector<std::int32_t> step{3, 4, 4, 4, 5, 7, -1};
    const std::vector<std::int32_t> collider{1, 1, 3, 2, 1, 1, 1};
    const std::vector<std::int32_t> victim{2, 2, 4, 1, 2, 2, 2};
    const auto e = davn::pipeline::collision_events_per_step(8, step, collider, victim);
    CHECK(e == std::vector<std::int32_t>{0, 0, 0, 1, 2, 0, 0, 1});
}

TEST_CASE("collision events: one begun before the first step is not counted at step 0", "[pipeline][replay]") {
    // (1,2) at steps -1 and 0 began before the trace (a warm-up); (3,4) at -2 is long over
    // and (5,6) at -2 then 0 is a new event at 0.
    const std::vector<std::int32_t> step{-2, -2, -1, 0, 0};
    const std::vector<std::int32_t> collider{3, 5, 1, 1, 5};
    const std::vector<std::int32_t> victim{4, 6, 2, 2, 6};
    const auto e = davn::pipeline::collision_events_per_step(2, step, collider, victim);
    CHECK(e == std::vector<std::int32_t>{1, 0});
}

TEST_CASE("replay writes a valid dataset whose content follows the trace", "[pipeline][replay]") {
    TempDir dir;
    const auto trace = make_trace(dir, {});
    const auto out = dir / "ds.h5";
    const auto r = run_davn({"replay", trace.string(), "-o", out.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto report = davn::pipeline::validate_file(out);
    CHECK(report.violations.empty());
    CHECK(report.schema_version == "dataset-v2");

    const davn::formats::DatasetReader dataset(out);
    const auto c = dataset.read();
    CHECK(dataset.steps() == 50);
    CHECK(c.observations.size() == 50 * 4 * 9);
    // Collision rows at 4.0 and 4.4 s are one event beginning at step 10; 8.0 s is another at step 20.
    CHECK(c.collisions[10] == 1);
    CHECK(c.collisions[11] == 0);
    CHECK(c.collisions[20] == 1);
    CHECK(std::accumulate(c.collisions.begin(), c.collisions.end(), 0) == 2);
    // Every vehicle of every step is either served or uncovered.
    CHECK(std::all_of(c.vehicles.begin(), c.vehicles.end(), [](auto v) { return v == 30; }));
    const auto& info = dataset.info();
    CHECK(info.trace_content_hash == davn::formats::TraceReader(trace).info().content_hash);
    CHECK_FALSE(info.config.empty());
    CHECK(info.config_sha256 == davn::sha256_hex(info.config));
    CHECK(info.leader_attributes);
}

TEST_CASE("replay of the same inputs gives the same bytes", "[pipeline][replay][determinism]") {
    TempDir dir;
    const auto trace = make_trace(dir, {});
    REQUIRE(run_davn({"replay", trace.string(), "-o", (dir / "a.h5").string(), "-q", "--per-vehicle"}).status == 0);
    // HDF5 timestamps have 1 s resolution: a run in a later second would show them.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    REQUIRE(run_davn({"replay", trace.string(), "-o", (dir / "b.h5").string(), "-q", "--per-vehicle"}).status == 0);
    CHECK(davn::sha256_file(dir / "a.h5") == davn::sha256_file(dir / "b.h5"));

    SECTION("another seed changes the UAV heights and the content hash") {
        REQUIRE(run_davn({"replay", trace.string(), "-o", (dir / "c.h5").string(), "-q", "--per-vehicle", "--seed", "2"})
                    .status == 0);
        CHECK(davn::formats::canonical_hash(dir / "c.h5") != davn::formats::canonical_hash(dir / "a.h5"));
    }
}

TEST_CASE("replay without leader attributes gives NaN risky and blocking times and warns", "[pipeline][replay]") {
    TempDir dir;
    FcdShape shape;
    shape.leaders = false;
    const auto trace = make_trace(dir, shape);
    const auto r = run_davn({"replay", trace.string(), "-o", (dir / "ds.h5").string()});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("warning: trace 'trace.h5' has no leader attributes: risky and blocking times are NaN"));
    const auto o = davn::formats::DatasetReader(dir / "ds.h5").read().observations;
    for (std::size_t k = 0; k < o.size(); k += 9) {
        CHECK(std::isnan(o[k + 7]));
        CHECK(std::isnan(o[k + 8]));
    }
}

TEST_CASE("replay finds risky and blocking vehicles from the leader columns", "[pipeline][replay]") {
    TempDir dir;
    const auto trace = make_trace(dir, {});
    REQUIRE(run_davn({"replay", trace.string(), "-o", (dir / "ds.h5").string(), "-q", "--per-vehicle"}).status == 0);
    const auto c = davn::formats::DatasetReader(dir / "ds.h5").read(true);
    const auto& vehicle = c.pv_vehicle;
    const auto& risky = c.pv_risky_time;
    const auto& blocking = c.pv_blocking_time;
    const auto ids = davn::formats::TraceReader(trace).tables().vehicle_id;
    // v1 drives 30 m/s, 10 m behind a 25 m/s leader: TTC 2 s < 3 s, risky every step (D24),
    // so at step t its episode is (t + 1) * 0.4 s long (D26). The ambulance v0 follows
    // v1 at 2 pi 637 / 30 - 5 = 128 m, beyond 25 m: nobody blocks it (D25).
    std::size_t seen = 0;
    for (std::size_t k = 0; k < vehicle.size(); ++k) {
        const auto step = k / 30;
        if (ids[static_cast<std::size_t>(vehicle[k])] == "v1") {
            CHECK_THAT(risky[k], Catch::WithinAbs(0.4 * static_cast<double>(step + 1), 1e-9));
            ++seen;
        } else {
            CHECK(risky[k] == 0.0);
        }
        CHECK(blocking[k] == 0.0);
    }
    CHECK(seen == 50);
}

TEST_CASE("replay refuses a trace whose step is not the configured period", "[pipeline][replay][errors]") {
    TempDir dir;
    FcdShape shape;
    shape.step_s = 0.1;
    const auto trace = make_trace(dir, shape);
    const auto r = run_davn({"replay", trace.string(), "-o", (dir / "ds.h5").string()});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("cannot replay 'trace.h5': its step is 0.1 s, the configured period scenario.step_s is 0.4 s"));
    CHECK_FALSE(fs::exists(dir / "ds.h5"));
    // With a matching period it is replayed.
    CHECK(run_davn({"replay", trace.string(), "-o", (dir / "ds.h5").string(), "--set", "scenario.step_s=0.1", "-q"})
              .status == 0);
}

TEST_CASE("replay's errors: a file's exit 1, the command line's 2, and an existing output is kept", "[pipeline][replay][errors]") {
    TempDir dir;
    const auto trace = make_trace(dir, {});
    davn::test::write_file(dir / "ds.h5", "precious");
    auto r = run_davn({"replay", trace.string(), "-o", (dir / "ds.h5").string()});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("exists; use --force to replace it"));
    CHECK(davn::test::read_file(dir / "ds.h5") == "precious");

    r = run_davn({"replay", trace.string(), "-o", (dir / "x.h5").string(), "--set", "uav.range=1"});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("unknown config key 'uav.range'"));
    r = run_davn({"replay", trace.string(), "-o", (dir / "x.h5").string(), "--config", (dir / "none.toml").string()});
    CHECK(r.status == 1);
    r = run_davn({"replay", (dir / "missing.h5").string(), "-o", (dir / "x.h5").string()});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("missing.h5': no such file"));
    CHECK_FALSE(fs::exists(dir / "x.h5"));

    r = run_davn({"replay", trace.string(), "-o", (dir / "ds.h5").string(), "--force", "-q"});
    CHECK(r.status == 0);
    CHECK(davn::pipeline::validate_file(dir / "ds.h5").violations.empty());
}

namespace {

// Replays in a child process that is killed (SIGKILL: no clean-up of any
// kind) once the writer reports two chunks of steps on disk. The writer runs
// in the replay's own reader process: both are killed, as a scheduler kills
// a job.
davn::ExitStatus replay_killed_after_two_chunks(const fs::path& trace, const fs::path& out, bool force) {
    auto child = davn::Process::fork([&] {
        davn::pipeline::ReplayOptions o;
        o.trace = trace;
        o.output = out;
        o.force = force;
        o.config.seed = 5;
        o.progress = false;
        int chunks = 0;
        o.on_chunk = [&](std::uint64_t) {
            if (++chunks == 2) {
                ::kill(::getppid(), SIGKILL);
                std::raise(SIGKILL);
            }
        };
        davn::pipeline::replay(o);
        return 0;
    });
    return child.wait();
}

} // namespace

TEST_CASE("a replay killed while writing leaves nothing under the final name", "[pipeline][replay][atomic]") {
    TempDir dir;
    FcdShape shape;
    shape.steps = 3000;  // three chunks of 1024 steps
    shape.vehicles = 5;
    const auto trace = make_trace(dir, shape);
    const auto out = dir / "ds.h5";
    CHECK(replay_killed_after_two_chunks(trace, out, false).signal == SIGKILL);
    CHECK_FALSE(fs::exists(out));

    SECTION("and never damages an existing file") {
        REQUIRE(run_davn({"replay", trace.string(), "-o", out.string(), "-q"}).status == 0);
        const auto before = davn::sha256_file(out);
        CHECK(replay_killed_after_two_chunks(trace, out, true).signal == SIGKILL);
        CHECK(davn::sha256_file(out) == before);
    }
}

TEST_CASE("a dataset knows the traffic it was made from", "[pipeline][replay][provenance]") {
    // The fixture run: davn traffic --density 10 --seed 1 --aggressive 1 --emergency 0
    // --warmup 1808 --duration 40 (its manifest.json).
    TempDir dir;
    const auto run = davn::test::source_dir() / "data/fixtures/ring-collision";
    REQUIRE(run_davn({"ingest", run.string(), "-o", (dir / "t.h5").string()}).status == 0);
    REQUIRE(run_davn({"replay", (dir / "t.h5").string(), "-o", (dir / "d.h5").string(), "-q"}).status == 0);
    const davn::formats::TraceReader trace(dir / "t.h5");
    const davn::formats::DatasetReader dataset(dir / "d.h5");
    for (const auto& [file, record] : {std::pair{dir / "t.h5", trace.info().traffic},
                                       std::pair{dir / "d.h5", dataset.info().traffic}}) {
        const auto traffic = davn::pipeline::run_inputs(record, file);
        REQUIRE(traffic.has_value());
        CHECK(traffic->parameters.density_veh_per_km == 10.0);
        CHECK(traffic->parameters.seed == 1);
        CHECK(traffic->parameters.aggressive_share == 1.0);
        CHECK(traffic->parameters.emergency_share == 0.0);
        CHECK(traffic->parameters.warmup_ms == 1'808'000);
        CHECK(traffic->parameters.duration_ms == 40'000);
        CHECK(traffic->sumo_version == "Eclipse SUMO sumo Version 1.15.0");
        CHECK(traffic->scenario_sha256.size() == 64);
    }
    // FCD recorded elsewhere has no traffic run to tell of.
    const auto fcd = make_trace(dir, {}, "plain.h5");
    CHECK(davn::formats::TraceReader(fcd).info().traffic.empty());
}

TEST_CASE("replay says what it was given when that is not a trace", "[pipeline][replay][errors]") {
    TempDir dir;
    const auto trace = make_trace(dir, {});
    REQUIRE(run_davn({"replay", trace.string(), "-o", (dir / "d.h5").string(), "-q"}).status == 0);
    auto r = run_davn({"replay", (dir / "d.h5").string(), "-o", (dir / "e.h5").string(), "-q"});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("is a dataset (dataset-v2), not a trace: replay takes a trace made by 'davn "
                                      "ingest'"));
    r = run_davn({"replay", (dir / "fcd.xml").string(), "-o", (dir / "e.h5").string(), "-q"});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("is not a trace but SUMO FCD XML: make a trace of it first with 'davn ingest " +
                                      (dir / "fcd.xml").string() + " -o TRACE.h5'"));
    CHECK_FALSE(fs::exists(dir / "e.h5"));
}

TEST_CASE("a traffic key given to replay is a usage error naming where it belongs", "[pipeline][replay][errors]") {
    TempDir dir;
    const auto trace = make_trace(dir, {});
    const auto r = run_davn({"replay", trace.string(), "--set", "scenario.aggressive_share=0.3", "-o",
                             (dir / "d.h5").string()});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("davn: error: 'scenario.aggressive_share' at --set "
                                      "scenario.aggressive_share=0.3 is a traffic parameter, not a replay one: it "
                                      "belongs to 'davn traffic --aggressive' or a sweep's [traffic] aggressive"));
    CHECK_FALSE(fs::exists(dir / "d.h5"));
}
