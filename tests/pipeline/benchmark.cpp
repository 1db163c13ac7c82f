// SPDX-License-Identifier: MIT
// Benchmark task files: what they fix, their hash, and their errors.
// End to end (make, a submission, score, davn.benchmark.evaluate) is
// tests/python/test_benchmark.py's.
#include "common/error.hpp"
#include "pipeline/benchmark.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

namespace fs = std::filesystem;
using davn::test::TempDir;

namespace {

const std::string task_text = R"(name = "t"
version = 1
[traffic]
densities = [10, 25]
duration = 60
[split]
train = [1]
test = [2, 3]
[replay]
"uav.range_m" = 300.0
[metric]
energy_weight = 0.2
)";

std::string error_of(const fs::path& file, const std::string& text) {
    davn::test::write_file(file, text);
    try {
        davn::pipeline::load_task(file);
    } catch (const davn::Error& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("a task file fixes traffic, split, replay and metric, under a hash of its content",
          "[pipeline][benchmark]") {
    TempDir dir;
    davn::test::write_file(dir / "t.toml", task_text);
    const auto t = davn::pipeline::load_task(dir / "t.toml");
    CHECK(t.name == "t");
    CHECK(t.scenario.empty());  // davn's ring
    CHECK(t.scenario_name == "ring");
    CHECK(t.baselines == std::vector<std::string>{"report", "hover", "random-waypoint", "greedy"});
    CHECK_THAT(t.weights.energy, Catch::WithinRel(0.2, 1e-15));
    CHECK(t.weights.coverage == 1.0);  // the default
    CHECK(t.replay_toml == "seed = 1\n\n[uav]\nrange_m = 300.0\n");  // the seed always, as sweeps write configs
    // The sweep: every split's seeds, the baselines as the grid, the split kept.
    const auto sweep = davn::pipeline::task_sweep_text(t);
    CHECK_THAT(sweep, Catch::Contains("seeds = [1, 2, 3]\n") && Catch::Contains("duration = 60\n") &&
                          Catch::Contains("\"trajectory.policy\" = [\"report\", \"hover\", \"random-waypoint\", \"greedy\"]") &&
                          Catch::Contains("[split]\ntrain = [1]\ntest = [2, 3]\n") &&
                          Catch::Contains("config = \"task-config.toml\""));
    CHECK(t.sha256.size() == 64);

    // Comments leave the hash; a value changes it.
    davn::test::write_file(dir / "c.toml", "# a comment\n" + task_text);
    CHECK(davn::pipeline::load_task(dir / "c.toml").sha256 == t.sha256);
    auto other = task_text;
    other.replace(other.find("300.0"), 5, "350.0");
    davn::test::write_file(dir / "o.toml", other);
    CHECK(davn::pipeline::load_task(dir / "o.toml").sha256 != t.sha256);

    // A scenario without ellipses has no report baseline (D31).
    davn::test::write_file(dir / "h.toml", R"(name = "h"
version = 1
[traffic]
scenario = "highway"
scales = [1.0]
[split]
test = [1, 2]
)");
    const auto h = davn::pipeline::load_task(dir / "h.toml");
    CHECK(h.scenario == davn::test::source_dir() / "data/scenarios/highway");
    CHECK(h.baselines == std::vector<std::string>{"hover", "random-waypoint", "greedy"});
}

TEST_CASE("task file errors name the file and place", "[pipeline][benchmark]") {
    TempDir dir;
    const auto f = dir / "t.toml";
    const auto with = [&](const std::string& from, const std::string& to) {
        auto text = task_text;
        text.replace(text.find(from), from.size(), to);
        return error_of(f, text);
    };
    CHECK_THAT(with("test = [2, 3]", "test = [2]"), Catch::Contains("'split.test' must list 2 traffic seeds or more"));
    CHECK_THAT(with("train = [1]", "train = [2]"),
               Catch::Contains("seed 2 in 'split.test' at " + f.string() + ":8:8 is in another split too"));
    CHECK_THAT(with("duration = 60", "seeds = [1]"),
               Catch::Contains("'traffic.seeds' at " + f.string() + ":5:1: a task's traffic seeds are its [split]'s"));
    CHECK_THAT(with("\"uav.range_m\"", "\"uav.rnge_m\""),
               Catch::Contains("unknown config key 'uav.rnge_m' at " + f.string() + ":10:16") &&
                   Catch::Contains("did you mean 'uav.range_m'?"));
    CHECK_THAT(with("\"uav.range_m\" = 300.0", "\"trajectory.policy\" = \"hover\""),
               Catch::Contains("'replay.trajectory.policy' at " + f.string() + ":10:23: the entrants choose"));
    CHECK_THAT(with("energy_weight", "energy_wieght"),
               Catch::Contains("unknown task key 'metric.energy_wieght' at " + f.string() + ":12:1") &&
                   Catch::Contains("did you mean 'metric.energy_weight'?"));
    CHECK_THAT(with("version = 1", "version = 0"), Catch::Contains("'version' must be a whole number >= 1"));
    CHECK_THAT(with("[traffic]", "[traffic]\nscenario = \"nowhere\""),
               Catch::Contains("no scenario 'nowhere': neither a folder beside the task nor one of davn's scenarios"));
    CHECK_THAT(with("densities", "densites"),
               Catch::Contains("unknown task key 'traffic.densites' at " + f.string() + ":4:1") &&
                   Catch::Contains("did you mean 'traffic.densities'?"));
    CHECK_THAT(with("version = 1", "version = 1\nbaselines = [\"hover\", \"hovr\"]"),
               Catch::Contains("invalid baseline 'hovr' at " + f.string() + ":3:13") &&
                   Catch::Contains("did you mean 'hover'?"));
    CHECK_THAT(with("version = 1", "version = 1\nbaselines = [\"greedy\"]"),
               Catch::Contains("'baselines' must include \"hover\": the UAVs start at its points"));
    CHECK_THAT(with("energy_weight = 0.2", "energy_weight = \"0.2\""),
               Catch::Contains("wrong type for 'metric.energy_weight' at " + f.string() + ":12:17: expected a number"));
    CHECK_THAT(with("energy_weight = 0.2", "sort = \"coverag\""),
               Catch::Contains("invalid 'metric.sort' 'coverag': no such metric; did you mean 'coverage'? at " +
                               f.string() + ":12:8"));
    CHECK_THAT(with("[traffic]", "[traffic]\nscenario = 5"),
               Catch::Contains("wrong type for 'traffic.scenario' at " + f.string() + ":4:12: expected a string"));
    CHECK_THAT(error_of(dir / "empty.toml", ""),
               Catch::Contains("task " + (dir / "empty.toml").string() + ": 'name' must be a plain name"));
    CHECK_THROWS_WITH(davn::pipeline::load_task(dir / "none.toml"),
                      "cannot read task '" + (dir / "none.toml").string() + "': no such file");
    CHECK_THAT(with("name = \"t\"", "name = \"a b\""), Catch::Contains("'name' must be a plain name"));
}

TEST_CASE("the shipped tasks' hashes are those their boards in docs/BENCHMARK.md name", "[pipeline][benchmark]") {
    // A task edited without its boards remade fails here: examples/benchmark_boards.sh remakes them.
    const auto doc = davn::test::read_file(davn::test::source_dir() / "docs/BENCHMARK.md");
    for (const std::string name : {"ring", "highway"}) {
        const auto t = davn::pipeline::load_task(davn::test::source_dir() / "data/benchmarks" / (name + ".toml"));
        INFO(name);
        CHECK_THAT(doc, Catch::Contains(fmt::format("Task `{}` version {}, sha256 `{}`", name, t.version, t.sha256)));
    }
}
