// SPDX-License-Identifier: MIT
// davn score comparing rows: the t interval against tables, sorting and
// grouping over traffic seeds on a real sweep (two 20 s SUMO runs).
#include "common/text.hpp"
#include "pipeline/statistics.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

namespace fs = std::filesystem;
using davn::test::run_davn;
using davn::test::TempDir;

TEST_CASE("the t quantile and the 95 % interval of a mean", "[pipeline][score][statistics]") {
    // t(0.975, dof) from the tables (NIST/SEMATECH e-Handbook, 1.3.6.7.2), to their 3 decimals.
    const std::map<std::size_t, double> table{{1, 12.706}, {2, 4.303}, {4, 2.776}, {10, 2.228}, {29, 2.045}, {100, 1.984}};
    for (const auto& [dof, t] : table) {
        CHECK_THAT(davn::pipeline::student_t_quantile(0.975, dof), Catch::WithinAbs(t, 5e-4));
    }
    // {1, 2, 3}: mean 2, s = 1, half-width t(0.975, 2) / sqrt(3) = 4.302653 / 1.732051 = 2.484138.
    const std::vector<double> v{1.0, 2.0, 3.0};
    const auto m = davn::pipeline::mean_interval(v);
    CHECK(m.n == 3);
    CHECK(m.mean == 2.0);
    CHECK_THAT(m.half_width, Catch::WithinAbs(2.484138, 1e-6));
    CHECK_THAT(m.low(), Catch::WithinAbs(2.0 - 2.484138, 1e-6));
    // One value has a mean and no interval.
    const std::vector<double> one{5.0};
    CHECK(davn::pipeline::mean_interval(one).mean == 5.0);
    CHECK(std::isnan(davn::pipeline::mean_interval(one).half_width));
}

TEST_CASE("davn score over a sweep with two seeds and a range grid: sorted rows, and groups over the seeds",
          "[pipeline][score][sweep]") {
    TempDir dir;
    davn::test::write_file(dir / "s.toml",
                           "name = \"cmp\"\n[traffic]\ndensities = [10]\nseeds = [3, 4]\nduration = 20\n[replay]\n"
                           "config = \"" + (davn::test::source_dir() / "data/configs/report.toml").string() +
                               "\"\n[replay.grid]\n\"trajectory.policy\" = [\"report\", \"hover\"]\n"
                               "\"uav.range_m\" = [300, 400]\n[split]\ntrain = [3]\ntest = [4]\n");
    const auto out = dir / "out";
    auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "-j", "2", "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);

    r = run_davn({"score", out.string(), "--json"});
    REQUIRE(r.status == 0);
    const auto rows = nlohmann::json::parse(r.out)["scores"];
    REQUIRE(rows.size() == 8);
    for (std::size_t i = 1; i < rows.size(); ++i) CHECK(rows[i - 1]["reward"] >= rows[i]["reward"]);
    // The table names what differs between rows: the trajectories and the range; the traces by their files.
    r = run_davn({"score", out.string()});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("reward: per step, sum over UAVs of 1 * served/vehicles - 0.1 * E_i/E_ref") &&
                          Catch::Contains(" range_m ") && Catch::Contains(" 300.0 ") && Catch::Contains(" 400.0 "));
    for (const auto& row : rows) {
        CHECK(fs::exists(out / "traces" / (row["trace"].get<std::string>() + ".h5")));
        CHECK_THAT(r.out, Catch::Contains(row["dataset"].get<std::string>()));
    }

    SECTION("--by policy: one row per policy and range, the mean and interval of its two seeds") {
        r = run_davn({"score", out.string(), "--by", "policy", "--json"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        const auto groups = nlohmann::json::parse(r.out)["groups"];
        REQUIRE(groups.size() == 4);
        std::set<std::pair<std::string, double>> settings;
        for (std::size_t g = 0; g < groups.size(); ++g) {
            const auto& group = groups[g];
            settings.emplace(group["parameters"]["trajectory.policy"], group["parameters"]["uav.range_m"]);
            CHECK(group["n"] == 2);
            CHECK(group["traffic_seeds"] == nlohmann::json::array({3, 4}));
            if (g > 0) CHECK(groups[g - 1]["reward"]["mean"] >= group["reward"]["mean"]);
            // The rows it stands for, by hand: mean and mean +- t(0.975, 1) * s / sqrt(2), where t(0.975, 1) =
            // tan(0.475 pi) = 12.7062 (the Cauchy quantile, which t with one degree of freedom is).
            std::vector<double> rewards;
            for (const auto& row : rows) {
                if (row["parameters"]["trajectory.policy"] == group["parameters"]["trajectory.policy"] &&
                    row["parameters"]["uav.range_m"] == group["parameters"]["uav.range_m"])
                    rewards.push_back(row["reward"].get<double>());
            }
            REQUIRE(rewards.size() == 2);
            const double mean = (rewards[0] + rewards[1]) / 2;
            const double s = std::abs(rewards[0] - rewards[1]) / std::sqrt(2.0);
            CHECK_THAT(group["reward"]["mean"].get<double>(), Catch::WithinRel(mean, 1e-12));
            CHECK_THAT(group["reward"]["high"].get<double>() - mean, Catch::WithinAbs(12.7062 * s / std::sqrt(2.0), 1e-4 * s + 1e-15));
        }
        CHECK(settings.size() == 4);
        r = run_davn({"score", out.string(), "--by", "density,policy"});
        REQUIRE(r.status == 0);
        CHECK_THAT(r.out, Catch::Contains("density policy range_m   n") &&
                              Catch::Contains("95 % interval over traffic seeds (Student's t"));
        r = run_davn({"score", out.string(), "--by", "policy", "--csv"});
        REQUIRE(r.status == 0);
        CHECK_THAT(r.out, Catch::StartsWith("trajectory.policy,") && Catch::Contains(",n,traffic_seeds,reward_mean,"));
    }
    SECTION("two sweep folders: each row's path starts with its folder") {
        r = run_davn({"score", out.string(), (out / "index.json").string(), "--json"});
        REQUIRE(r.status == 0);
        const auto both = nlohmann::json::parse(r.out)["scores"];
        REQUIRE(both.size() == 16);
        for (const auto& row : both) CHECK_THAT(row["dataset"].get<std::string>(), Catch::StartsWith(out.string() + "/datasets/"));
    }
    SECTION("--split test keeps the test seed's datasets; one seed has no interval") {
        r = run_davn({"score", out.string(), "--split", "test", "--csv"});
        REQUIRE(r.status == 0);
        const auto lines = davn::split_lines(r.out);
        REQUIRE(lines.size() == 5);  // the header and four datasets
        CHECK_THAT(lines[0], Catch::StartsWith("dataset,trace,split,trajectory_source,") &&
                                 Catch::Contains(",uav.range_m,"));
        for (std::size_t i = 1; i < lines.size(); ++i) CHECK_THAT(lines[i], Catch::Contains(",test,policy "));
        r = run_davn({"score", out.string(), "--split", "test", "--by", "policy"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("cannot give a 95 % interval for trajectory.policy=") &&
                              Catch::Contains(" uav.range_m=") &&
                              Catch::Contains("it has 1 traffic seed (4); an interval needs 2 or more"));
        r = run_davn({"score", out.string(), "--split", "tes"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("invalid --split 'tes': sweep 'cmp' has the splits \"train\" or \"test\"") &&
                              Catch::Contains("did you mean 'test'?"));
    }
}
