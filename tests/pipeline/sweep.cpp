// SPDX-License-Identifier: MIT
// davn sweep end to end with real SUMO runs of 20 simulated seconds.
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "pipeline/validate.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>

namespace fs = std::filesystem;
using davn::test::run_davn;
using davn::test::TempDir;

namespace {

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(davn::test::read_file(p)); }

} // namespace

TEST_CASE("a sweep runs each stage once and reuses what is stored", "[pipeline][sweep]") {
    TempDir dir;
    davn::test::write_file(dir / "s.toml", davn::test::short_sweep_text(R"("uav.range_m" = [400, 450])"));
    const auto out = dir / "out";
    auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "-j", "2"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("4 jobs, 4 to run, 0 up to date"));

    const auto index = read_json(out / "index.json");
    REQUIRE(index["datasets"].size() == 2);
    std::vector<std::string> files;
    for (const auto& d : index["datasets"]) {
        const auto file = out / d["dataset"].get<std::string>();
        files.push_back(file.string());
        CHECK(davn::pipeline::validate_file(file).violations.empty());
        CHECK(d["parameters"]["density"] == 10);
        CHECK(d["parameters"]["duration_s"] == 20);
        CHECK(fs::exists(out / d["trace"].get<std::string>()));
        CHECK(fs::exists(out / d["run"].get<std::string>() / "manifest.json"));
    }
    CHECK(index["datasets"][0]["parameters"]["uav.range_m"] == 400);
    CHECK(index["datasets"][1]["parameters"]["uav.range_m"] == 450);
    // stdout lists the datasets, then the index.
    CHECK_THAT(r.out, Catch::Contains(files[0]) && Catch::Contains(files[1]) && Catch::EndsWith("index.json\n"));
    CHECK(read_json(out / "jobs.json")["jobs"].size() == 4);
    // The sweep file and its base config are kept beside the index.
    CHECK(davn::test::read_file(out / index["sweep_file"].get<std::string>()) ==
          davn::test::read_file(dir / "s.toml"));
    CHECK(davn::test::read_file(out / index["base_config"].get<std::string>()) ==
          davn::test::read_file(davn::test::source_dir() / "data/configs/report.toml"));

    SECTION("davn score of the sweep folder scores every dataset of its index, best first, with its parameters") {
        r = run_davn({"score", "--json", out.string()});
        INFO(r.err);
        REQUIRE(r.status == 0);
        const auto doc = nlohmann::json::parse(r.out);
        CHECK(doc["sort"] == "reward");
        const auto rows = doc["scores"];
        REQUIRE(rows.size() == 2);
        std::set<std::string> listed, scored;
        for (const auto& d : index["datasets"]) listed.insert(d["dataset"].get<std::string>());
        for (std::size_t i = 0; i < 2; ++i) {
            // Paths as the index holds them, the trace by its file's name, every parameter.
            scored.insert(rows[i]["dataset"].get<std::string>());
            const auto entry = std::find_if(index["datasets"].begin(), index["datasets"].end(),
                                            [&](const auto& d) { return d["dataset"] == rows[i]["dataset"]; });
            REQUIRE(entry != index["datasets"].end());
            CHECK(rows[i]["trace"] == fs::path((*entry)["trace"].get<std::string>()).stem().string());
            CHECK(rows[i]["parameters"]["uav.range_m"] == (*entry)["parameters"]["uav.range_m"]);
            CHECK(rows[i]["parameters"]["density"] == 10);
        }
        CHECK(scored == listed);
        CHECK(rows[0]["reward"].get<double>() >= rows[1]["reward"].get<double>());
        r = run_davn({"score", dir.path().string()});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("it has no index.json"));
    }
    SECTION("a second run does no work") {
        r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string()});
        REQUIRE(r.status == 0);
        CHECK_THAT(r.err, Catch::Contains("4 jobs, 0 to run, 4 up to date"));
    }
    SECTION("changing one replay value reruns only that replay") {
        const auto run_dir = out / index["datasets"][0]["run"].get<std::string>();
        const auto trace = out / index["datasets"][0]["trace"].get<std::string>();
        const auto run_time = fs::last_write_time(run_dir / "manifest.json");
        const auto trace_sum = davn::sha256_file(trace);
        davn::test::write_file(dir / "s.toml", davn::test::short_sweep_text(R"("uav.range_m" = [400, 480])"));
        r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string()});
        REQUIRE(r.status == 0);
        CHECK_THAT(r.err, Catch::Contains("4 jobs, 1 to run, 3 up to date"));
        CHECK(fs::last_write_time(run_dir / "manifest.json") == run_time);
        CHECK(davn::sha256_file(trace) == trace_sum);
    }
    SECTION("-j1 and -j2 give the same bytes from the same stored trace") {
        std::vector<std::string> before;
        for (const auto& d : index["datasets"]) {
            before.push_back(davn::sha256_file(out / d["dataset"].get<std::string>()));
        }
        fs::remove_all(out / "datasets");
        r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "-j", "1"});
        REQUIRE(r.status == 0);
        CHECK_THAT(r.err, Catch::Contains("4 jobs, 2 to run, 2 up to date"));
        for (std::size_t i = 0; i < before.size(); ++i) {
            CHECK(davn::sha256_file(out / index["datasets"][i]["dataset"].get<std::string>()) == before[i]);
        }
    }
}

TEST_CASE("sweep file errors exit 1 and name the key", "[pipeline][sweep][errors]") {
    TempDir dir;
    auto check = [&](const std::string& text, const std::string& message) {
        davn::test::write_file(dir / "s.toml", text);
        const auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", (dir / "out").string()});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains(message));
    };
    check("[traffic]\ndensities = [10]\nspeed = 3\n", "unknown sweep key 'traffic.speed'");
    check("[traffic]\ndensites = [10]\nseeds = [1]\n",
          "unknown sweep key 'traffic.densites' at " + (dir / "s.toml").string() +
              ":2:1; did you mean 'traffic.densities'?");
    check("[traffic]\nseeds = [1]\n", "missing 'traffic.densities'");
    check("[traffic]\ndensities = [10]\n", "missing 'traffic.seeds'");
    check(davn::test::short_sweep_text(R"("uav.range" = [1, 2])"),
          "unknown config key 'uav.range' at " + (dir / "s.toml").string() +
              ":9:1 (replay.grid); did you mean 'uav.range_m'?");
    check(davn::test::short_sweep_text(R"("traffic.density" = [10, 20])"),
          "'traffic.density' at " + (dir / "s.toml").string() +
              ":9:1 (replay.grid) is a traffic parameter, not a replay one: it belongs to 'davn traffic --density' "
              "or a sweep's [traffic] densities");
    check(davn::test::short_sweep_text(R"("queue.discipline" = ["preemptive", "fifo"])"),
          "invalid value 'fifo' for 'queue.discipline' at " + (dir / "s.toml").string() +
              ":9:1 (replay.grid): must be \"preemptive\" or \"nonpreemptive\"");
    check(davn::test::short_sweep_text(R"("uav.range_m" = ["far"])"), "wrong type for 'uav.range_m'");
    check(davn::test::short_sweep_text(R"("uav.speeds_kmh" = [5, 10])"), "the key holds a list, so give a list of lists");
    check("[traffic]\ndensities = [-5]\nseeds = [1]\n", "invalid value -5 for 'traffic.densities' at " + (dir / "s.toml").string() +
                                              ":2:13: must be a number above 0");
    check("[traffic]\nseeds = [1]\ndensities = [10]\nduration = 3600.1\n",
          "invalid value 3600.1 s for 'traffic.duration' at " + (dir / "s.toml").string() +
              ":4:12: must be a positive multiple of the 0.4 s step");
    check("[traffic]\nseeds = [1]\ndensities = [10]\nduration = 0.0001\n", "invalid value 0.0001 for 'traffic.duration' at " +
                                                                   (dir / "s.toml").string() +
                                                                   ":4:12: finer than a millisecond");
    check("[traffic]\nseeds = [1]\ndensities = [10]\naggressive = 0.9\nemergency = 0.2\n",
          "invalid value 0.9 for 'traffic.aggressive' at " + (dir / "s.toml").string() +
              ":4:14 with 'traffic.emergency' = 0.2 at " + (dir / "s.toml").string() +
              ":5:13: the shares sum above 1");
    CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("a failed sweep counts each job once, and its error agrees with its summary", "[pipeline][sweep][errors]") {
    TempDir dir;
    // A scenario SUMO cannot load: the one traffic job fails at once, and
    // the ingest and both replays that need it are skipped.
    fs::create_directories(dir / "data/scenarios");
    fs::copy(davn::test::source_dir() / "data/scenarios/ring", dir / "data/scenarios/ring", fs::copy_options::recursive);
    davn::test::write_file(dir / "data/scenarios/ring/vtypes.add.xml", "<additional><vType id=\n");
    davn::test::write_file(dir / "s.toml", davn::test::short_sweep_text(R"("uav.range_m" = [400, 450])"));
    const auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", (dir / "out").string(), "-q"},
                            {"DAVN_DATA_DIR=" + (dir / "data").string()});
    INFO(r.err);
    CHECK(r.status == 1);
    const auto lines = davn::split_lines(r.err);
    REQUIRE(lines.size() >= 2);
    CHECK(lines[lines.size() - 2] == "sweep t: 0 ran, 0 reused, 1 failed, 3 skipped");
    CHECK(lines.back() == "davn: error: sweep t: 1 job failed, 3 skipped (they need a failed one); see the logs above");
}

TEST_CASE("a sweep over another scenario runs its demand kind over its road", "[pipeline][sweep][scenario]") {
    TempDir dir;
    // The highway's own flows at two scales: its demand is by scale, and its
    // replays take the scenario's defaults (hover over the road, D31).
    davn::test::write_file(dir / "s.toml", fmt::format(R"(name = "hw"
[traffic]
scenario = "{}"
scales = [1, 2]
seeds = [3]
duration = 20
warmup = 20
[replay.grid]
"uav.range_m" = [300.0, 500.0]
)",
                                                       (davn::test::source_dir() / "data/scenarios/highway").string()));
    const auto out = dir / "out";
    auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "-j", "2"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto plan = read_json(out / "jobs.json");
    CHECK(plan["scenario"] == "sweep/scenarios/highway");
    CHECK(fs::exists(out / "sweep/scenarios/highway/highway.rou.xml"));
    const auto& first = plan["jobs"][0]["command"];
    CHECK(std::find(first.begin(), first.end(), "--scale") != first.end());
    CHECK(std::find(first.begin(), first.end(), "--density") == first.end());
    // A replay's config holds what the sweep set: the grid's key and the seed.
    CHECK(davn::test::read_file(out / plan["jobs"][2]["inputs"][1].get<std::string>()) ==
          "seed = 1\n\n[uav]\nrange_m = 300.0\n");
    const auto index = read_json(out / "index.json");
    REQUIRE(index["datasets"].size() == 4);
    std::set<double> scales;
    for (const auto& d : index["datasets"]) {
        scales.insert(d["parameters"]["scale"].get<double>());
        const auto file = out / d["dataset"].get<std::string>();
        CHECK(davn::pipeline::validate_file(file).violations.empty());
        const auto shown = run_davn({"inspect", file.string()});
        CHECK_THAT(shown.out, Catch::Contains("policy hover") || Catch::Contains("policy = \"hover\""));
    }
    CHECK(scales == std::set<double>{1.0, 2.0});
}
