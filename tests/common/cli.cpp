// SPDX-License-Identifier: MIT
#include "common/text.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using davn::test::run_davn;

TEST_CASE("davn --version names the version and commit", "[cli]") {
    const auto r = run_davn({"--version"});
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("davn 0.") && Catch::Contains("(commit "));
}

TEST_CASE("davn --help lists the subcommands", "[cli]") {
    const auto r = run_davn({"--help"});
    CHECK(r.status == 0);
    for (const char* sub : {"traffic", "ingest", "replay", "validate", "inspect", "sweep"}) {
        CHECK_THAT(r.out, Catch::Contains(sub));
    }
}

TEST_CASE("usage errors exit 2", "[cli]") {
    SECTION("no subcommand") { CHECK(run_davn({}).status == 2); }
    SECTION("unknown subcommand") {
        const auto r = run_davn({"frobnicate"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("frobnicate"));
    }
    SECTION("unknown option") { CHECK(run_davn({"--no-such-option"}).status == 2); }
}

TEST_CASE("every command-line error has the one davn: error: form", "[cli]") {
    struct Row {
        std::vector<std::string> args;
        std::string message;
    };
    const Row rows[] = {
        {{"sweep", "s.toml", "-j", "0"}, "davn: error: --jobs: Value 0 not in range 1 to 256; see 'davn sweep --help'\n"},
        {{"replay", "t.h5"}, "davn: error: --output is required; see 'davn replay --help'\n"},
        {{"replay", "-o", "d.h5"}, "davn: error: TRACE is required; see 'davn replay --help'\n"},
        {{"traffic", "--density", "abc", "--seed", "1", "-o", "x"},
         "davn: error: invalid --density 'abc': expected a number\n"},
        {{"frobnicate"}, "davn: error: unknown subcommand 'frobnicate'; see 'davn --help'\n"},
    };
    for (const auto& row : rows) {
        const auto r = run_davn(row.args);
        INFO(row.args.front());
        CHECK(r.status == 2);
        CHECK(r.err == row.message);  // one line, no help text after it
    }
}

// The one rule for exit statuses (README, "Command reference"): 2 for a
// wrong command line (an unknown flag, a missing or bad argument, a bad
// --set), 1 for anything about a file or what it holds (missing,
// unreadable, damaged, invalid: a config or sweep file's unknown key or bad
// value too). Every subcommand, each row one run; {dir} is a folder of
// files made here. Rows of `traffic` fail before SUMO starts.
TEST_CASE("every subcommand exits 2 for its command line and 1 for its files", "[cli][errors]") {
    davn::test::TempDir dir;
    const auto d = dir.path().string();
    const auto fixture = (davn::test::source_dir() / "data/fixtures/ring-collision").string();
    auto made = run_davn({"ingest", fixture, "-o", d + "/trace.h5"});
    REQUIRE(made.status == 0);
    made = run_davn({"replay", d + "/trace.h5", "-o", d + "/ds.h5", "-q"});
    REQUIRE(made.status == 0);
    davn::test::write_file(dir / "badkey.toml", "[uav]\nrange = 4\n");
    davn::test::write_file(dir / "enum.toml", "[channel]\ninterference = \"al\"\n");
    davn::test::write_file(dir / "traffic.toml", "[traffic]\ndensity = 25\n");
    davn::test::write_file(dir / "sweep-key.toml", "name = \"a\"\n[traffic]\ndensities = [10]\nspeed = 3\n");
    davn::test::write_file(dir / "sweep-grid.toml", "name = \"a\"\n[traffic]\ndensities = [10]\nseeds = [1]\n[replay.grid]\n"
                                                    "\"uav.rnge_m\" = [300]\n");
    davn::test::write_file(dir / "fcd.xml", "<fcd-export>\n  <timestep time=\"0.00\">\n    <vehicle id=\"v\" x=\"a\" "
                                            "y=\"0\" speed=\"0\" lane=\"e_0\"/>\n  </timestep>\n</fcd-export>\n");
    davn::test::write_file(dir / "bad.net.xml", "<net>\n  <location convBoundary=\"0,0,10,10\"/>\n  <edge id=\"e\">\n"
                                                "    <lane id=\"e_0\" index=\"0\" length=\"10\"/>\n  </edge>\n</net>\n");
    const auto fcd = fixture + "/fcd.xml.gz";
    davn::test::write_file(dir / "damaged.h5", "not HDF5\n");
    davn::test::write_file(dir / "mine.csv", "time,uav,x,y,z\n0,1,0,0\n");
    for (const char* name : {"highway", "town"})
        fs::copy(davn::test::source_dir() / "data/scenarios" / name, dir / name, fs::copy_options::recursive);
    fs::create_directories(dir / "no-network");
    davn::test::write_file(dir / "no-network/cars.rou.xml", "<routes/>\n");
    davn::test::write_file(dir / "sweep-demand.toml", "name = \"a\"\n[traffic]\nscenario = \"highway\"\n"
                                                      "densities = [10]\nseeds = [1]\n");

    struct Row {
        std::vector<std::string> args;  // "{dir}" stands for the folder
        int status;
        std::string message;            // a fragment of stderr's last line
    };
    const Row rows[] = {
        // traffic: its flags; a scenario folder that is not there is a file's.
        {{"traffic", "--density", "10", "-o", "{dir}/run"}, 2, "davn: error: --seed is required"},
        {{"traffic", "--density", "10", "--seed", "1", "-o", "{dir}/run", "--colour"}, 2,
         "davn: error: the following argument was not expected: --colour"},
        {{"traffic", "--density", "10", "--seed", "1", "--duration", "1.0001", "-o", "{dir}/run"}, 2,
         "invalid --duration '1.0001': finer than a millisecond"},
        {{"traffic", "--density", "10", "--seed", "1", "--scenario", "{dir}/none", "-o", "{dir}/run"}, 1,
         "cannot find scenario folder '{dir}/none'"},
        {{"traffic", "--scale", "1", "--seed", "1", "--scenario", "{dir}/no-network", "-o", "{dir}/run"}, 1,
         "scenario folder '{dir}/no-network' has no network"},
        // a parameter of another demand kind than the scenario's, or its own missing
        {{"traffic", "--density", "10", "--seed", "1", "--scenario", "{dir}/highway", "-o", "{dir}/run"}, 2,
         "--density does not apply to scenario 'highway' ('{dir}/highway'), whose demand is by scale: give --scale"},
        {{"traffic", "--seed", "1", "--scenario", "{dir}/town", "-o", "{dir}/run"}, 2,
         "missing --rate: scenario 'town' ('{dir}/town') takes its demand by rate"},
        // ingest
        {{"ingest", "{dir}/none.xml", "-o", "{dir}/t.h5"}, 1, "cannot read '{dir}/none.xml': no such file or folder"},
        {{"ingest", "{dir}/fcd.xml", "-o", "{dir}/t.h5"}, 1, "fcd.xml:3:"},
        {{"ingest", "{dir}/fcd.xml", "--colour", "-o", "{dir}/t.h5"}, 2, "not expected: --colour"},
        {{"ingest", fcd, "--net", "{dir}/none.net.xml", "-o", "{dir}/t.h5"}, 1,
         "cannot read network '{dir}/none.net.xml': no such file"},
        {{"ingest", fcd, "--net", "{dir}/bad.net.xml", "-o", "{dir}/t.h5"}, 1,
         "cannot read lane 'e_0' at bad.net.xml:4:5: it has no shape"},
        {{"ingest", fixture, "--net", "{dir}/bad.net.xml", "-o", "{dir}/t.h5"}, 2,
         "--collisions, --emergency-type and --net apply to FCD file input; a run folder brings its own"},
        // replay: the trace, the config file and its keys, --set, --trajectories
        {{"replay", "{dir}/none.h5", "-o", "{dir}/x.h5"}, 1, "cannot open '{dir}/none.h5': no such file"},
        {{"replay", "{dir}/damaged.h5", "-o", "{dir}/x.h5"}, 1, "{dir}/damaged.h5"},
        {{"replay", "{dir}/trace.h5", "--colour", "-o", "{dir}/x.h5"}, 2, "not expected: --colour"},
        {{"replay", "{dir}/trace.h5", "-o", "{dir}/ds.h5"}, 1, "'{dir}/ds.h5' exists; use --force to replace it"},
        {{"replay", "{dir}/trace.h5", "--config", "{dir}/none.toml", "-o", "{dir}/x.h5"}, 1,
         "cannot read config '{dir}/none.toml': no such file"},
        {{"replay", "{dir}/trace.h5", "--config", "{dir}/badkey.toml", "-o", "{dir}/x.h5"}, 1,
         "unknown config key 'uav.range' at {dir}/badkey.toml:2:1; did you mean 'uav.range_m'?"},
        {{"replay", "{dir}/trace.h5", "--config", "{dir}/enum.toml", "-o", "{dir}/x.h5"}, 1,
         "invalid value 'al' for 'channel.interference' at {dir}/enum.toml:2:16: must be \"all\" or \"none\"; did "
         "you mean 'all'?"},
        {{"replay", "{dir}/trace.h5", "--config", "{dir}/traffic.toml", "-o", "{dir}/x.h5"}, 1,
         "'traffic.density' at {dir}/traffic.toml:2:1 is a traffic parameter, not a replay one: it belongs to 'davn "
         "traffic --density' or a sweep's [traffic] densities"},
        {{"replay", "{dir}/trace.h5", "--set", "uav.rang_m=3", "-o", "{dir}/x.h5"}, 2,
         "unknown config key 'uav.rang_m' at --set uav.rang_m=3; did you mean 'uav.range_m'?"},
        {{"replay", "{dir}/trace.h5", "--set", "queue.discipline=preemtive", "-o", "{dir}/x.h5"}, 2,
         "invalid value 'preemtive' for 'queue.discipline' at --set queue.discipline=preemtive: must be "
         "\"preemptive\" or \"nonpreemptive\"; did you mean 'preemptive'?"},
        {{"replay", "{dir}/trace.h5", "--set", "uav.range_m=-3", "-o", "{dir}/x.h5"}, 2,
         "invalid value -3 for 'uav.range_m' at --set uav.range_m=-3: must be > 0"},
        {{"replay", "{dir}/trace.h5", "--trajectories", "{dir}/none.csv", "-o", "{dir}/x.h5"}, 1, "{dir}/none.csv"},
        {{"replay", "{dir}/trace.h5", "--trajectories", "{dir}/mine.csv", "-o", "{dir}/x.h5"}, 1, "cannot parse mine.csv:2"},
        // trajectories
        {{"trajectories", "{dir}/none.h5", "-o", "{dir}/t.csv"}, 1, "cannot open '{dir}/none.h5': no such file"},
        {{"trajectories", "{dir}/trace.h5", "--colour", "-o", "{dir}/t.csv"}, 2, "not expected: --colour"},
        {{"trajectories", "{dir}/trace.h5", "--policy", "hovr", "-o", "{dir}/t.csv"}, 2,
         "invalid value 'hovr' for 'trajectory.policy' at --set trajectory.policy=hovr: must be \"report\", "
         "\"hover\", \"random-waypoint\", \"greedy\" or \"file\"; did you mean 'hover'?"},
        {{"trajectories", "{dir}/trace.h5", "--config", "{dir}/badkey.toml", "-o", "{dir}/t.csv"}, 1,
         "unknown config key 'uav.range' at {dir}/badkey.toml:2:1"},
        // score
        {{"score", "{dir}/none.h5"}, 1, "cannot open '{dir}/none.h5': no such file"},
        {{"score", "{dir}/trace.h5"}, 1, "'{dir}/trace.h5' is a trace"},
        {{"score", "{dir}/ds.h5", "--colour"}, 2, "not expected: --colour"},
        {{"score", "{dir}/ds.h5", "--sort", "coverag"}, 2,
         "invalid --sort 'coverag': no such metric; did you mean 'coverage'?"},
        {{"score", "{dir}/ds.h5", "--split", "test"}, 2,
         "--split needs sweeps' output folders only: their indexes say which traffic seeds each split holds"},
        {{"score", "{dir}/ds.h5", "--by", "polcy"}, 2,
         "invalid --by 'polcy': no parameter of these scores is named so; did you mean 'policy'?"},
        {{"score", "{dir}/ds.h5", "--by", "policy"}, 2, "it has 1 traffic seed"},
        // benchmark
        {{"benchmark", "make", "{dir}/none.toml", "-o", "{dir}/b"}, 1, "cannot read task '{dir}/none.toml': no such file"},
        {{"benchmark", "score", "{dir}", "{dir}/sub"}, 1,
         "cannot read the benchmark folder {dir}: it has no task.json (made by 'davn benchmark make')"},
        {{"benchmark", "score", "{dir}", "--name", "x"}, 2, "--name names a submission: give its folder"},
        {{"benchmark", "mak"}, 2, "unknown subcommand 'benchmark mak'; see 'davn benchmark --help'"},
        // validate
        {{"validate", "{dir}/none.h5"}, 1, "cannot open '{dir}/none.h5': no such file"},
        {{"validate", "{dir}/damaged.h5"}, 1, "{dir}/damaged.h5"},
        {{"validate", "{dir}/ds.h5", "--colour"}, 2, "not expected: --colour"},
        // inspect
        {{"inspect", "{dir}/none.h5"}, 1, "cannot open '{dir}/none.h5': no such file"},
        {{"inspect", "{dir}/ds.h5", "--colour"}, 2, "not expected: --colour"},
        // sweep: the sweep file, its keys and its grid's config keys
        {{"sweep", "{dir}/none.toml"}, 1, "cannot read sweep '{dir}/none.toml': no such file"},
        {{"sweep", "{dir}/sweep-key.toml", "--colour"}, 2, "not expected: --colour"},
        {{"sweep", "{dir}/sweep-key.toml", "--plan", "-o", "{dir}/out"}, 1,
         "unknown sweep key 'traffic.speed' at {dir}/sweep-key.toml:4:1"},
        {{"sweep", "{dir}/sweep-grid.toml", "--plan", "-o", "{dir}/out"}, 1,
         "unknown config key 'uav.rnge_m' at {dir}/sweep-grid.toml:6:1 (replay.grid); did you mean 'uav.range_m'?"},
        {{"sweep", "{dir}/sweep-key.toml", "-j", "0"}, 2, "--jobs: Value 0 not in range 1 to 256"},
        {{"sweep", "{dir}/sweep-demand.toml", "--plan", "-o", "{dir}/out"}, 1,
         "'traffic.densities' at {dir}/sweep-demand.toml:4:13 does not apply to scenario 'highway', whose demand is by "
         "scale: give 'traffic.scales'"},
        // release
        {{"release", "{dir}/none.json", "-o", "{dir}/rel", "--name", "a", "--version", "1.0.0", "--date",
          "2024-01-01"},
         1, "the input '{dir}/none.json'"},
        {{"release", "{dir}/ds.h5", "-o", "{dir}/rel", "--name", "a", "--version", "1.0", "--date", "2024-01-01"}, 2,
         "invalid --version '1.0'"},
        {{"release", "{dir}/ds.h5", "-o", "{dir}/rel", "--name", "a", "--version", "1.0.0", "--colour"}, 2,
         "not expected: --colour"},
        // verify
        {{"verify", "{dir}/nobag"}, 1, "cannot verify '{dir}/nobag': no such folder"},
        {{"verify", "{dir}", "--regenerate=nope"}, 2, "--regenerate"},
        {{"verify", "{dir}", "--colour"}, 2, "not expected: --colour"},
    };
    const auto expand = [&](std::string s) {
        for (auto at = s.find("{dir}"); at != std::string::npos; at = s.find("{dir}", at + d.size())) {
            s.replace(at, 5, d);
        }
        return s;
    };
    std::set<std::string> covered;
    for (const auto& row : rows) {
        std::vector<std::string> args;
        for (const auto& a : row.args) args.push_back(expand(a));
        const auto r = run_davn(args);
        const auto last = davn::split_lines(r.err).empty() ? std::string() : davn::split_lines(r.err).back();
        INFO(fmt::format("davn {}", fmt::join(args, " ")));
        INFO(r.err);
        CHECK(r.status == row.status);
        CHECK_THAT(last, Catch::StartsWith("davn: error: ") && Catch::Contains(expand(row.message)));
        covered.insert(row.args.front());
    }
    CHECK(covered == std::set<std::string>{"traffic", "ingest", "replay", "trajectories", "score", "benchmark",
                                           "validate", "inspect", "sweep", "release", "verify"});
}
