// SPDX-License-Identifier: MIT
// A sweep's [split] of traffic seeds: checked against the seeds, recorded in
// the plan and the index, and kept out of every key.
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using davn::test::run_davn;
using davn::test::TempDir;
using json = nlohmann::json;

namespace {

json read_json(const fs::path& p) { return json::parse(davn::test::read_file(p)); }

// Two 20 s chains (seeds 1 and 2), one replay each, and `split` appended.
std::string sweep_text(const std::string& split) {
    return "name = \"sp\"\n[traffic]\ndensities = [10]\nseeds = [1, 2]\nduration = 20\n[replay]\nconfig = \"" +
           (davn::test::source_dir() / "data/configs/report.toml").string() + "\"\n" + split;
}

std::vector<std::string> job_keys(const fs::path& jobs_json) {
    // Held here: a range-for over read_json(...)["jobs"] would outlive the parsed plan.
    const auto plan = read_json(jobs_json);
    std::vector<std::string> keys;
    for (const auto& j : plan["jobs"]) keys.push_back(j["key"].get<std::string>());
    return keys;
}

} // namespace

TEST_CASE("a split names only traffic seeds of the sweep, each in one list", "[pipeline][sweep][split][errors]") {
    TempDir dir;
    const auto file = (dir / "s.toml").string();
    auto check = [&](const std::string& split, const std::string& message) {
        davn::test::write_file(dir / "s.toml", sweep_text(split));
        const auto r = run_davn({"sweep", file, "-o", (dir / "out").string(), "--plan"});
        CHECK(r.status == 1);  // a sweep file's content
        CHECK_THAT(r.err, Catch::Contains(message));
    };
    // The [split] table starts on line 8 of sweep_text's file.
    check("[split]\ntrain = [1]\ntest = [3]\n",
          "invalid seed 3 in 'split.test' at " + file + ":10:9: not one of 'traffic.seeds' [1, 2]");
    check("[split]\ntrain = [1, 2]\nval = [2]\n",
          "seed 2 in 'split.val' at " + file + ":10:8 is also in 'split.train' at " + file +
              ":9:13: a traffic seed belongs to one split");
    check("[split]\ntrain = [1, 1]\n", "seed 1 in 'split.train' at " + file + ":9:13 is also in 'split.train'");
    check("[split]\ntrain = [1]\nvalidation = [2]\n", "unknown sweep key 'split.validation' at " + file + ":10:1");
    check("[split]\ntrain = 1\n", "wrong type for 'split.train' at " + file + ":9:9: expected a list of traffic seeds");
    check("[split]\ntrain = [1.5]\n", "wrong type for 'split.train' at " + file + ":9:10: expected whole traffic seeds");
    davn::test::write_file(dir / "s.toml", "split = [1, 2]\n" + sweep_text(""));
    const auto r = run_davn({"sweep", file, "-o", (dir / "out").string(), "--plan"});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("wrong type for 'split' at " + file + ":1:9: expected a table"));
    CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("a split is recorded in the plan and the index and changes no key", "[pipeline][sweep][split]") {
    TempDir dir;
    davn::test::write_file(dir / "plain.toml", sweep_text(""));
    auto r = run_davn({"sweep", (dir / "plain.toml").string(), "-o", (dir / "plain").string(), "--plan"});
    REQUIRE(r.status == 0);
    CHECK_FALSE(read_json(dir / "plain" / "jobs.json").contains("split"));

    // Listed out of order, and seed 2 in no split.
    davn::test::write_file(dir / "s.toml", sweep_text("[split]\ntest = []\ntrain = [1]\n"));
    const auto out = dir / "out";
    r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(job_keys(out / "jobs.json") == job_keys(dir / "plain" / "jobs.json"));

    const auto plan = read_json(out / "jobs.json");
    CHECK(plan["split"] == json::parse(R"({"train": [1], "test": []})"));
    const auto index = read_json(out / "index.json");
    CHECK(index["split"] == json::parse(R"({"train": [1], "test": []})"));
    REQUIRE(index["datasets"].size() == 2);
    for (const auto& d : index["datasets"]) {
        if (d["parameters"]["traffic_seed"] == 1) {
            CHECK(d["split"] == "train");
        } else {
            CHECK(d["split"].is_null());
        }
    }

    SECTION("--index from jobs.json alone writes the same index") {
        const auto before = davn::test::read_file(out / "index.json");
        fs::remove(out / "index.json");
        r = run_davn({"sweep", (out / "jobs.json").string(), "--index"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        CHECK(davn::test::read_file(out / "index.json") == before);
    }
}
