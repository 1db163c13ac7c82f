// SPDX-License-Identifier: MIT
// Placements end to end (D28, D29): trajectory files in and out of the CLI,
// the round trip of the report's policy, bad files, and davn score.
#include "common/sha256.hpp"
#include "formats/dataset.hpp"
#include "formats/h5.hpp"
#include "pipeline/score.hpp"
#include "pipeline/validate.hpp"
#include "common/text.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace fs = std::filesystem;
using davn::test::read_file;
using davn::test::run_davn;
using davn::test::TempDir;
using davn::test::write_file;

namespace {

// The SUMO-made fixture: 100 steps of 0.4 s from 1808 s, 40 vehicles.
fs::path fixture_trace(const TempDir& dir) {
    const auto trace = dir / "trace.h5";
    const auto r = run_davn({"ingest", (davn::test::source_dir() / "data/fixtures/ring-collision").string(), "-o",
                             trace.string()});
    REQUIRE(r.status == 0);
    return trace;
}

davn::formats::DatasetColumns columns(const fs::path& dataset) { return davn::formats::DatasetReader(dataset).read(); }

// A CSV with `uavs` UAVs hovering at (x0 + 10 i, 0, z) at every fixture step.
// `t0` shifts the times.
std::string hover_csv(int uavs, double z = 120.0, double t0 = 1808.0) {
    std::string csv = "time,uav,x,y,z\n";
    for (int t = 0; t < 100; ++t)
        for (int i = 1; i <= uavs; ++i) csv += fmt::format("{:g},{},{},0,{}\n", t0 + 0.4 * t, i, 10 * i, z);
    return csv;
}

} // namespace

TEST_CASE("report's trajectories through a file give the same observations but the energy (D28)",
          "[pipeline][placement]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    REQUIRE(run_davn({"replay", trace.string(), "-o", (dir / "seeded.h5").string(), "-q"}).status == 0);
    for (const char* file : {"report.csv", "report.h5"}) {
        INFO(file);
        auto r = run_davn({"trajectories", "--policy", "report", trace.string(), "-o", (dir / file).string()});
        REQUIRE(r.status == 0);
        r = run_davn({"replay", trace.string(), "--trajectories", (dir / file).string(), "-o",
                      (dir / (std::string(file) + ".ds.h5")).string(), "-q"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        const auto a = columns(dir / "seeded.h5"), b = columns(dir / (std::string(file) + ".ds.h5"));
        REQUIRE(a.observations.size() == b.observations.size());
        for (std::size_t k = 0; k < a.observations.size(); ++k) {
            const auto f = k % 9;
            if (f == 6) {
                // mean_energy: the move term takes the chord over the step, not the arc (D28).
                CHECK_THAT(b.observations[k], Catch::WithinRel(a.observations[k], 1e-5));  // seen: 2.7e-6
            } else if (std::isnan(a.observations[k])) {
                CHECK(std::isnan(b.observations[k]));
            } else {
                REQUIRE(b.observations[k] == a.observations[k]);
            }
        }
        const davn::formats::DatasetReader ds(dir / (std::string(file) + ".ds.h5"));
        CHECK_THAT(ds.info().trajectory_source, Catch::StartsWith(std::string("file ") + file + " sha256 "));
    }
    CHECK(davn::formats::DatasetReader(dir / "seeded.h5").info().trajectory_source == "policy report");
}

TEST_CASE("hovering at the ring's quadrants leaves no vehicle uncovered", "[pipeline][placement]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    REQUIRE(run_davn({"trajectories", "--policy", "hover", trace.string(), "-o", (dir / "hover.csv").string()}).status == 0);
    CHECK_THAT(read_file(dir / "hover.csv"), Catch::Contains("1808,1,637,0,125\n") && Catch::Contains("1808,3,-637,"));
    REQUIRE(run_davn({"replay", trace.string(), "--trajectories", (dir / "hover.csv").string(), "-o",
                      (dir / "hover.h5").string(), "-q"}).status == 0);
    REQUIRE(run_davn({"replay", trace.string(), "--set", "trajectory.policy=hover", "-o", (dir / "policy.h5").string(),
                      "-q"}).status == 0);
    for (const char* ds : {"hover.h5", "policy.h5"}) {
        const auto c = columns(dir / ds);
        for (const auto u : c.uncovered_vehicles) REQUIRE(u == 0);
    }
    const auto s = davn::pipeline::score_dataset(dir / "hover.h5");
    CHECK(s.coverage == 1.0);
}

TEST_CASE("any number of UAVs from a file, and heights only above the ground", "[pipeline][placement]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    for (int uavs : {1, 7, 64}) {
        write_file(dir / "u.csv", hover_csv(uavs, 300.0));  // above the seeded walk's 150 m
        const auto out = dir / fmt::format("u{}.h5", uavs);
        const auto r = run_davn({"replay", trace.string(), "--trajectories", (dir / "u.csv").string(), "-o",
                                 out.string(), "-q"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        CHECK(davn::formats::DatasetReader(out).info().uav_count == uavs);
        const auto v = davn::pipeline::validate_file(out);
        INFO(v.violations.size());
        CHECK(v.violations.empty());
    }
}

TEST_CASE("a dataset of a trajectory file stores what flew: the file, its UAVs, none of the policies' keys",
          "[pipeline][placement][config]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    write_file(dir / "three.csv", hover_csv(3));
    const auto sha = davn::sha256_file(dir / "three.csv");
    auto r = run_davn({"replay", trace.string(), "--trajectories", (dir / "three.csv").string(), "-o",
                       (dir / "a.h5").string(), "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto config = davn::formats::DatasetReader(dir / "a.h5").info().config;
    CHECK_THAT(config, Catch::Contains("[uav]\ncount = 3\nrange_m = 500.0\n"));
    CHECK_THAT(config, Catch::Contains("[trajectory]\npolicy = \"file\"\nfile = \"three.csv\"\nfile_sha256 = \"" +
                                       sha + "\"\n\n[channel]\n"));
    CHECK_THAT(config, !Catch::Contains("speeds_kmh") && !Catch::Contains("center_x_m"));
    write_file(dir / "a.toml", config);

    // Its config replays again with the same file to the same dataset, and
    // says what it needs without it.
    r = run_davn({"replay", trace.string(), "--config", (dir / "a.toml").string(), "--trajectories",
                  (dir / "three.csv").string(), "-o", (dir / "b.h5").string(), "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(davn::formats::DatasetReader(dir / "b.h5").info().content_hash ==
          davn::formats::DatasetReader(dir / "a.h5").info().content_hash);
    const auto a_toml = (dir / "a.toml").string();
    r = run_davn({"replay", trace.string(), "--config", a_toml, "-o", (dir / "c.h5").string(), "-q"});
    CHECK(r.status == 1);
    CHECK(r.err == "davn: error: cannot replay trajectory.policy \"file\" at " + a_toml +
                       ":13:10: its positions come with a trajectory file: give --trajectories FILE (the file of "
                       "sha256 " + sha + ")\n");
    write_file(dir / "two.csv", hover_csv(2));
    r = run_davn({"replay", trace.string(), "--config", a_toml, "--trajectories", (dir / "two.csv").string(), "-o",
                  (dir / "c.h5").string(), "-q"});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("invalid trajectory file for 'trajectory.file_sha256' at " + a_toml +
                                      ":15:15: 'two.csv' has sha256 " + davn::sha256_file(dir / "two.csv") +
                                      ", the config names the file of " + sha));
    // A count on the command line must be the file's.
    r = run_davn({"replay", trace.string(), "--set", "uav.count=2", "--trajectories", (dir / "three.csv").string(),
                  "-o", (dir / "c.h5").string(), "-q"});
    CHECK(r.status == 2);
    CHECK(r.err == "davn: error: invalid value 2 for 'uav.count' at --set uav.count=2: the trajectory file "
                   "'three.csv' has 3 UAVs\n");
    CHECK_FALSE(fs::exists(dir / "c.h5"));
    // The policies' positions are theirs: a file's cannot be exported again.
    r = run_davn({"trajectories", trace.string(), "--config", a_toml, "-o", (dir / "again.csv").string()});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("cannot write the positions of trajectory.policy \"file\" at " + a_toml));
}

TEST_CASE("uav.count flies more UAVs with one key", "[pipeline][placement][config]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    const auto r = run_davn({"replay", trace.string(), "--set", "uav.count=8", "--set", "trajectory.policy=hover",
                             "-o", (dir / "eight.h5").string(), "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const davn::formats::DatasetReader ds(dir / "eight.h5");
    CHECK(ds.info().uav_count == 8);
    CHECK_THAT(ds.info().config, Catch::Contains("[uav]\ncount = 8\n"));
    CHECK(davn::pipeline::validate_file(dir / "eight.h5").violations.empty());
    // The ring at 360 i / 8 degrees, radius 637 m (D29): UAV 3 at 90 degrees.
    const auto c = ds.read();
    CHECK_THAT(c.observations[2 * 9 + 0], Catch::WithinAbs(0.0, 1e-9));    // x
    CHECK_THAT(c.observations[2 * 9 + 1], Catch::WithinRel(637.0, 1e-12));  // y
}

TEST_CASE("bad trajectory files are refused naming the file and line, leaving no output",
          "[pipeline][placement][errors]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    const auto good = hover_csv(2);
    auto without_line = [&](int line) {  // 1-based, the header is line 1
        std::string out;
        int n = 0;
        for (const auto& l : davn::split_lines(good)) {
            if (++n != line) out += l + "\n";
        }
        return out;
    };
    auto replace = [&](const std::string& from, const std::string& to) {
        auto s = good;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    struct Case {
        const char* what;
        std::string text;
        std::string message;
    };
    const Case cases[] = {
        {"empty", "", "cannot read bad.csv: empty; a trajectory file starts with the header time,uav,x,y,z"},
        {"wrong header", "t,uav,x,y,z\n1808,1,0,0,100\n",
         "cannot read bad.csv:1: the header must name the columns time, uav, x, y, z; it names t, uav, x, y, z"},
        {"a UAV missing at one step", without_line(10),
         "cannot use bad.csv: UAV 1 has no position at step 4 (t = 1809.6 s); every UAV 1..2 needs one at every step "
         "of the trace"},
        // Times within half a step of a step match it; these are further off.
        {"shifted times", hover_csv(2, 120.0, 1807.7),
         "cannot use the position at bad.csv:2: time 1807.7 s is no step of the trace (within half a step, 0.2 s; the "
         "trace's steps run from 1808 s to 1847.6 s)"},
        {"times from 0", hover_csv(2, 120.0, 0.0),
         "cannot use the position at bad.csv:2: time 0 s is no step of the trace (within half a step, 0.2 s; the "
         "trace's steps run from 1808 s to 1847.6 s)"},
        {"NaN", replace("1808.4,1,10,0,120", "1808.4,1,nan,0,120"),
         "cannot use the position at bad.csv:4: (nan, 0, 120) is not finite"},
        {"z <= 0", replace("1808.4,1,10,0,120", "1808.4,1,10,0,0"),
         "cannot use the position at bad.csv:4: z = 0 must be above 0 (vehicles are at z = 0)"},
        {"not a number", replace("1808.4,1,10,0,120", "1808.4,1,ten,0,120"),
         "cannot parse x at bad.csv:4: 'ten' is not a number"},
        {"duplicate", good + "1808,1,5,5,110\n",
         "cannot use the position at bad.csv:202: UAV 1 at step 0 (t = 1808 s) is given already at line 2"},
        {"uav 0", replace("1808,1,", "1808,0,"),
         "cannot use the position at bad.csv:2: uav 0 is not a UAV number 1..64 (as a dataset's /uav)"},
        {"uav 65", replace("1808,1,", "1808,65,"),
         "cannot use the position at bad.csv:2: uav 65 is not a UAV number 1..64 (as a dataset's /uav)"},
    };
    for (const auto& c : cases) {
        INFO(c.what);
        write_file(dir / "bad.csv", c.text);
        const auto r = run_davn({"replay", trace.string(), "--trajectories", (dir / "bad.csv").string(), "-o",
                                 (dir / "out.h5").string(), "-q"});
        CHECK(r.status == 1);
        CHECK(r.err == "davn: error: " + c.message + "\n");
        CHECK_FALSE(fs::exists(dir / "out.h5"));
    }
    // A whole step missing: both UAVs of step 4 (lines 10 and 11).
    auto lines = davn::split_lines(good);
    lines.erase(lines.begin() + 9, lines.begin() + 11);
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    write_file(dir / "bad.csv", text);
    const auto r = run_davn({"replay", trace.string(), "--trajectories", (dir / "bad.csv").string(), "-o",
                             (dir / "out.h5").string(), "-q"});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("cannot use bad.csv: UAV 1 has no position at step 4 (t = 1809.6 s)"));
}

TEST_CASE("bad HDF5 trajectory files are refused naming the file and element", "[pipeline][placement][errors]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    // Two UAVs at every fixture step, as `davn trajectories` writes them.
    std::vector<double> time, xyz;
    for (int t = 0; t < 100; ++t) {
        time.push_back(1808.0 + 0.4 * t);
        xyz.insert(xyz.end(), {10, 0, 120, 20, 0, 120});
    }
    auto write = [&](std::vector<double> tm, std::vector<double> pos, std::vector<std::uint64_t> dims) {
        auto f = davn::formats::h5::File::create(dir / "bad.h5");
        f.root().write("time", std::span<const double>(tm));
        f.root().write("position", std::span<const double>(pos), dims);
        f.close();
    };
    auto refused = [&](const std::string& message) {
        const auto r = run_davn({"replay", trace.string(), "--trajectories", (dir / "bad.h5").string(), "-o",
                                 (dir / "out.h5").string(), "-q"});
        CHECK(r.status == 1);
        CHECK(r.err == "davn: error: " + message + "\n");
        CHECK_FALSE(fs::exists(dir / "out.h5"));
    };
    write(time, xyz, {100, 2, 3});
    REQUIRE(run_davn({"replay", trace.string(), "--trajectories", (dir / "bad.h5").string(), "-o",
                      (dir / "good.h5").string(), "-q"}).status == 0);
    auto z0 = xyz;
    z0[(3 * 2 + 1) * 3 + 2] = 0.0;  // step 3, UAV index 1
    write(time, z0, {100, 2, 3});
    refused("cannot use the position at bad.h5:/position[3, 1]: z = 0 must be above 0 (vehicles are at z = 0)");
    auto shifted = time;
    shifted[5] += 0.3;
    write(shifted, xyz, {100, 2, 3});
    refused("cannot use bad.h5:/time: element 5 = 1810.3 s is not step 5 of the trace (at 1810 s, within half a step)");
    write(time, std::vector<double>(xyz.begin(), xyz.begin() + 99 * 6), {99, 2, 3});
    refused("cannot read bad.h5: /position must be [T, U, 3] with T = 100 (the length of /time) and 1 <= U <= 64; it "
            "is [99, 2, 3]");
}

TEST_CASE("davn score: coverage, delay, energy and collisions of each dataset", "[pipeline][placement][score]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    REQUIRE(run_davn({"replay", trace.string(), "-o", (dir / "report.h5").string(), "-q"}).status == 0);
    REQUIRE(run_davn({"replay", trace.string(), "--set", "trajectory.policy=hover", "-o", (dir / "hover.h5").string(),
                      "-q"}).status == 0);
    // The score from the dataset's own columns, summed here independently.
    const auto c = columns(dir / "report.h5");
    double served = 0, vehicles = 0, delay = 0, spent = 0;
    long collisions = 0;
    for (std::size_t t = 0; t < c.time.size(); ++t) {
        vehicles += c.vehicles[t];
        collisions += c.collisions[t];
        for (std::size_t i = 0; i < 4; ++i) {
            const auto o = &c.observations[(t * 4 + i) * 9];
            served += o[4];
            if (o[4] > 0) delay += o[4] * o[5];
            spent += c.energy_move[t * 4 + i] + c.energy_d2d[t * 4 + i] + c.energy_d2v_sum[t * 4 + i];
        }
    }
    const auto s = davn::pipeline::score_dataset(dir / "report.h5");
    CHECK_THAT(s.coverage, Catch::WithinRel(served / vehicles, 1e-12));
    CHECK_THAT(s.mean_delay_s, Catch::WithinRel(delay / served, 1e-12));
    CHECK_THAT(s.energy_j_per_hour, Catch::WithinRel(spent / 4 * 3600.0 / (100 * 0.4), 1e-12));
    CHECK(s.collisions == collisions);
    CHECK(s.collisions == 2);  // the fixture's collision events (tests/pipeline/golden)
    CHECK(s.traffic->parameters.density_veh_per_km == 10.0);

    const auto r = run_davn({"score", (dir / "report.h5").string(), (dir / "hover.h5").string()});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("reward: ") && Catch::Contains("\ndataset ") && Catch::Contains("report.h5") &&
                          Catch::Contains("hover.h5") && Catch::Contains(" hover "));
    const auto j = run_davn({"score", "--json", (dir / "report.h5").string(), (dir / "hover.h5").string()});
    REQUIRE(j.status == 0);
    const auto rows = nlohmann::json::parse(j.out)["scores"];
    REQUIRE(rows.size() == 2);
    // Best first by reward: hover serves every vehicle here, the report's ellipses do not.
    CHECK(rows[0]["dataset"] == (dir / "hover.h5").string());
    CHECK(rows[1]["coverage"].get<double>() == s.coverage);
    CHECK(rows[0]["coverage"].get<double>() == 1.0);
    CHECK(rows[0]["trajectory_source"] == "policy hover");
    CHECK(rows[0]["parameters"]["trajectory.policy"] == "hover");
    // A trace is no dataset.
    const auto bad = run_davn({"score", trace.string()});
    CHECK(bad.status == 1);
    CHECK_THAT(bad.err, Catch::Contains("is a trace (trace-v2), not a dataset"));
}

TEST_CASE("UAVs that serve no vehicle: replay warns, score notes them", "[pipeline][placement][score]") {
    TempDir dir;
    const auto trace = fixture_trace(dir);
    // UAVs 3 and 4 hover 50 km away from the ring.
    const auto r = run_davn({"replay", trace.string(), "--set", "trajectory.policy=hover", "--set",
                             "trajectory.hover_x_m=[637, 0, 50000, 60000]", "--set", "trajectory.hover_y_m=[0, 637, 0, 0]",
                             "-o", (dir / "far.h5").string(), "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("warning: UAVs 3, 4 served no vehicle over the whole replay\n"));
    const auto s = davn::pipeline::score_dataset(dir / "far.h5");
    CHECK(s.idle_uavs == std::vector<std::size_t>{3, 4});
    REQUIRE(run_davn({"replay", trace.string(), "--set", "trajectory.policy=hover", "-o", (dir / "hover.h5").string(),
                      "-q"}).status == 0);
    const auto table = run_davn({"score", (dir / "far.h5").string(), (dir / "hover.h5").string()});
    REQUIRE(table.status == 0);
    CHECK_THAT(table.out, Catch::EndsWith("far.h5: UAVs 3, 4 served no vehicle over the whole replay\n"));
    CHECK_THAT(table.out, !Catch::Contains("hover.h5: UAV"));
    const auto j = run_davn({"score", "--json", (dir / "far.h5").string(), (dir / "hover.h5").string()});
    REQUIRE(j.status == 0);
    for (const auto& row : nlohmann::json::parse(j.out)["scores"]) {
        const bool far = row["dataset"] == (dir / "far.h5").string();
        CHECK(row["idle_uavs"] == (far ? nlohmann::json::array({3, 4}) : nlohmann::json::array()));
    }
    // One idle UAV is one.
    CHECK(davn::pipeline::idle_uavs_note(std::vector<std::size_t>{2}) == "UAV 2 served no vehicle over the whole replay");
}
