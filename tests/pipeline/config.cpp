// SPDX-License-Identifier: MIT
#include "pipeline/config.hpp"

#include "common/error.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

using davn::pipeline::Config;
using davn::pipeline::apply_override;
using davn::pipeline::load_config;
using davn::pipeline::normalised_text;
using davn::pipeline::parse_config;

TEST_CASE("report.toml is identical to the built-in defaults", "[pipeline][config]") {
    const auto from_file = load_config(davn::test::source_dir() / "data/configs/report.toml");
    CHECK(normalised_text(from_file) == normalised_text(Config{}));
}

TEST_CASE("normalised text lists every key and reads back to the same config", "[pipeline][config]") {
    Config c;
    apply_override(c, "uav.range_m=420.5");
    apply_override(c, "queue.discipline=nonpreemptive");
    apply_override(c, "trajectory.rotation_deg=[0, 90, 0, 90]");
    apply_override(c, "seed=7");
    const auto text = normalised_text(c);
    for (const auto& key : davn::pipeline::config_keys()) {
        const auto leaf = key.substr(key.find('.') + 1);
        if (key.starts_with("trajectory.file")) {
            CHECK_THAT(text, !Catch::Contains(leaf + " = "));  // a trajectory file's keys
        } else {
            CHECK_THAT(text, Catch::Contains(leaf + " = "));
        }
    }
    const auto back = parse_config(text, "normalised");
    CHECK(normalised_text(back) == text);
    CHECK(back.seed == 7);
    CHECK(back.params.uav.range_m == 420.5);
    CHECK(back.params.queue.discipline == davn::models::QueueDiscipline::nonpreemptive);
    CHECK(back.params.trajectory.rotation_deg == std::vector<double>{0, 90, 0, 90});
}

TEST_CASE("tangential.toml turns UAVs 2 and 4 and keeps the rest", "[pipeline][config]") {
    const auto c = load_config(davn::test::source_dir() / "data/configs/tangential.toml");
    CHECK(c.params.trajectory.rotation_deg == std::vector<double>{0, 90, 0, 90});
    Config expected;
    expected.params.trajectory.rotation_deg = {0, 90, 0, 90};
    CHECK(normalised_text(c) == normalised_text(expected));
}

TEST_CASE("an integer is accepted where a float is expected", "[pipeline][config]") {
    const auto c = parse_config("[uav]\nrange_m = 450\n", "t.toml");
    CHECK(c.params.uav.range_m == 450.0);
}

TEST_CASE("config errors name the key and place", "[pipeline][config][errors]") {
    using Catch::Matchers::Equals;
    SECTION("unknown key, with the nearest known one") {
        CHECK_THROWS_WITH(parse_config("[uav]\nrange = 4\n", "t.toml"),
                          Equals("unknown config key 'uav.range' at t.toml:2:1; did you mean 'uav.range_m'?"));
        CHECK_THROWS_WITH(parse_config("[uav]\ncolour = 4\n", "t.toml"),
                          Equals("unknown config key 'uav.colour' at t.toml:2:1"));
    }
    SECTION("a traffic key says where it belongs") {
        CHECK_THROWS_WITH(parse_config("[scenario]\naggressive_share = 0.3\n", "t.toml"),
                          Equals("'scenario.aggressive_share' at t.toml:2:1 is a traffic parameter, not a replay one: "
                                 "it belongs to 'davn traffic --aggressive' or a sweep's [traffic] aggressive; a "
                                 "dataset takes it from its trace"));
        Config c;
        CHECK_THROWS_WITH(apply_override(c, "scenario.densities_veh_per_km=[10]"),
                          Catch::StartsWith("'scenario.densities_veh_per_km' at --set scenario.densities_veh_per_km=[10] "
                                            "is a traffic parameter, not a replay one: it belongs to 'davn traffic "
                                            "--density'"));
        CHECK_THROWS_AS(apply_override(c, "scenario.lanes=2"), davn::UsageError);
    }
    SECTION("every traffic parameter, by davn traffic's name or a sweep's, says where it belongs") {
        struct Row {
            const char* key;
            const char* home;
        };
        // The options of 'davn traffic' and the keys of a sweep's [traffic] (README, docs/TRAFFIC.md).
        const Row rows[] = {
            {"density", "'davn traffic --density' or a sweep's [traffic] densities"},
            {"densities", "'davn traffic --density' or a sweep's [traffic] densities"},
            {"seed", "'davn traffic --seed' or a sweep's [traffic] seeds"},
            {"seeds", "'davn traffic --seed' or a sweep's [traffic] seeds"},
            {"duration", "'davn traffic --duration' or a sweep's [traffic] duration"},
            {"warmup", "'davn traffic --warmup' or a sweep's [traffic] warmup"},
            {"aggressive", "'davn traffic --aggressive' or a sweep's [traffic] aggressive"},
            {"emergency", "'davn traffic --emergency' or a sweep's [traffic] emergency"},
        };
        for (const auto& row : rows) {
            INFO(row.key);
            CHECK_THROWS_WITH(parse_config(fmt::format("[traffic]\n{} = 25\n", row.key), "t.toml"),
                              Equals(fmt::format("'traffic.{}' at t.toml:2:1 is a traffic parameter, not a replay one: "
                                                 "it belongs to {}; a dataset takes it from its trace",
                                                 row.key, row.home)));
            Config c;
            CHECK_THROWS_WITH(apply_override(c, fmt::format("traffic.{}=25", row.key)),
                              Equals(fmt::format("'traffic.{0}' at --set traffic.{0}=25 is a traffic parameter, not a "
                                                 "replay one: it belongs to {1}; a dataset takes it from its trace",
                                                 row.key, row.home)));
            CHECK(davn::pipeline::traffic_parameter_home(fmt::format("traffic.{}", row.key)) == row.home);
        }
        CHECK_FALSE(davn::pipeline::traffic_parameter_home("uav.range_m").has_value());
    }
    SECTION("a whole [traffic] table is the traffic stage's") {
        const auto rest = std::string(" the traffic stage's table: a replay config has no traffic parameters; they "
                                      "belong to 'davn traffic' or a sweep's [traffic], and a dataset takes them from "
                                      "its trace");
        CHECK_THROWS_WITH(parse_config("[traffic]\n", "t.toml"), Equals("'[traffic]' at t.toml:1:1 is" + rest));
        CHECK_THROWS_WITH(parse_config("seed = 2\n[traffic]\ncolour = 1\n", "t.toml"),
                          Equals("'traffic.colour' at t.toml:3:1 is in [traffic]," + rest));
        Config c;
        CHECK_THROWS_WITH(apply_override(c, "traffic={density=25}"),
                          Equals("'[traffic]' at --set traffic={density=25} is" + rest));
    }
    SECTION("unknown table") {
        CHECK_THROWS_WITH(parse_config("[uavs]\nrange_m = 4\n", "t.toml"),
                          Equals("unknown config key 'uavs.range_m' at t.toml:2:1; did you mean 'uav.range_m'?"));
    }
    SECTION("wrong type") {
        CHECK_THROWS_WITH(parse_config("[uav]\nrange_m = \"far\"\n", "t.toml"),
                          Equals("wrong type for 'uav.range_m' at t.toml:2:11: expected a number, got a string"));
    }
    SECTION("float where an integer is needed") {
        CHECK_THROWS_WITH(parse_config("[queue]\nsoc_cores = 4.5\n", "t.toml"),
                          Equals("wrong type for 'queue.soc_cores' at t.toml:2:13: expected an integer, got a number"));
    }
    SECTION("list of the wrong element type") {
        CHECK_THROWS_WITH(parse_config("[uav]\nspeeds_kmh = [1, \"x\", 3, 4]\n", "t.toml"),
                          Catch::StartsWith("wrong type for 'uav.speeds_kmh' at t.toml:2:"));
    }
    SECTION("bad enum word, with its place and the nearest allowed word") {
        CHECK_THROWS_WITH(parse_config("[channel]\ninterference = \"some\"\n", "t.toml"),
                          Equals("invalid value 'some' for 'channel.interference' at t.toml:2:16: must be \"all\" or "
                                 "\"none\""));
        CHECK_THROWS_WITH(parse_config("[channel]\ninterference = \"al\"\n", "t.toml"),
                          Equals("invalid value 'al' for 'channel.interference' at t.toml:2:16: must be \"all\" or "
                                 "\"none\"; did you mean 'all'?"));
        CHECK_THROWS_WITH(parse_config("[trajectory]\npolicy = \"random_waypoint\"\n", "t.toml"),
                          Equals("invalid value 'random_waypoint' for 'trajectory.policy' at t.toml:2:10: must be "
                                 "\"report\", \"hover\", \"random-waypoint\", \"greedy\" or \"file\"; did you mean "
                                 "'random-waypoint'?"));
        Config c;
        CHECK_THROWS_WITH(apply_override(c, "queue.service=rat"),
                          Equals("invalid value 'rat' for 'queue.service' at --set queue.service=rat: must be \"soc\" or "
                                 "\"rate\"; did you mean 'rate'?"));
        CHECK_THROWS_WITH(apply_override(c, "queue.service=fast"),  // no word is near
                          Equals("invalid value 'fast' for 'queue.service' at --set queue.service=fast: must be \"soc\" "
                                 "or \"rate\""));
    }
    SECTION("out-of-range value") {
        CHECK_THROWS_WITH(parse_config("[uav]\nrange_m = -3\n", "t.toml"),
                          Equals("invalid value -3 for 'uav.range_m' at t.toml:2:11: must be > 0"));
    }
    SECTION("syntax error") {
        CHECK_THROWS_WITH(parse_config("[uav\n", "t.toml"), Catch::StartsWith("cannot parse t.toml:1:"));
    }
    SECTION("missing file") {
        CHECK_THROWS_WITH(load_config("/nonexistent.toml"), Equals("cannot read config '/nonexistent.toml': no such file"));
    }
    SECTION("negative seed") {
        CHECK_THROWS_WITH(parse_config("seed = -1\n", "t.toml"), Equals("invalid value -1 for 'seed' at t.toml:1:8: must be >= 0"));
    }
    SECTION("bad override") {
        Config c;
        CHECK_THROWS_WITH(apply_override(c, "uav.range_m"), Equals("invalid --set 'uav.range_m': expected key=value"));
        CHECK_THROWS_WITH(apply_override(c, "uav.nope=1"), Equals("unknown config key 'uav.nope' at --set uav.nope=1"));
        CHECK_THROWS_WITH(apply_override(c, "uav.range_m=far"),
                          Catch::StartsWith("wrong type for 'uav.range_m' at --set uav.range_m=far"));
    }
    SECTION("a file's errors are data errors (exit 1), a command line's usage errors (exit 2)") {
        const auto is_usage = [](auto&& f) {
            try {
                f();
            } catch (const davn::UsageError&) {
                return 2;
            } catch (const davn::Error&) {
                return 1;
            }
            return 0;
        };
        CHECK(is_usage([] { parse_config("[uav]\nrange = 4\n", "t.toml"); }) == 1);
        CHECK(is_usage([] { parse_config("[uav]\nrange_m = -4\n", "t.toml"); }) == 1);
        CHECK(is_usage([] { parse_config("[channel]\ninterference = \"al\"\n", "t.toml"); }) == 1);
        CHECK(is_usage([] { load_config("/nonexistent.toml"); }) == 1);
        CHECK(is_usage([] {
            Config c;
            davn::pipeline::apply_value_text(c, "uav.rnge_m", "3", "s.toml:6:1 (replay.grid)");
        }) == 1);
        CHECK(is_usage([] {
            Config c;
            apply_override(c, "uav.rnge_m=3");
        }) == 2);
        CHECK(is_usage([] {
            Config c;
            apply_override(c, "uav.range_m=-3");
            davn::pipeline::validate(c);
        }) == 2);
    }
    SECTION("a sweep's grid value names the place the sweep gives") {
        Config c;
        CHECK_THROWS_WITH(davn::pipeline::apply_value_text(c, "uav.rnge_m", "300", "s.toml:6:1 (replay.grid)"),
                          Equals("unknown config key 'uav.rnge_m' at s.toml:6:1 (replay.grid); did you mean "
                                 "'uav.range_m'?"));
        CHECK_THROWS_WITH(davn::pipeline::apply_value_text(c, "uav.range_m", "\"far\"", "s.toml:6:1 (replay.grid)"),
                          Equals("wrong type for 'uav.range_m' at s.toml:6:1 (replay.grid): expected a number, got a "
                                 "string"));
        CHECK(davn::pipeline::value_text(c, "uav.rnge_m").empty());  // so the sweep's check names it at its place
    }
    SECTION("an empty table must be one of the config's") {
        CHECK_THROWS_WITH(parse_config("[uavs]\n", "t.toml"),
                          Equals("unknown config table '[uavs]' at t.toml:1:1; did you mean 'uav'?"));
        CHECK_NOTHROW(parse_config("[uav]\n", "t.toml"));
    }
}

TEST_CASE("uav.count sets U, and a per-UAV list is one value for all or one entry per UAV", "[pipeline][config]") {
    using davn::models::uav_count;
    SECTION("one key changes the count of the lists given as one value, in either order") {
        for (const auto& sets : {std::vector<std::string>{"uav.count=6", "uav.speeds_kmh=20"},
                                 std::vector<std::string>{"uav.speeds_kmh=20", "uav.count=6"}}) {
            Config c;
            for (const auto& s : sets) apply_override(c, s);
            apply_override(c, "trajectory.policy=random-waypoint");  // reads the speeds only
            CHECK_NOTHROW(davn::pipeline::validate(c));
            CHECK(uav_count(c.params) == 6);
            CHECK(c.params.uav.speeds_kmh == std::vector<double>(6, 20.0));
            // Written out in full: what flew.
            CHECK_THAT(normalised_text(c), Catch::Contains("count = 6\nspeeds_kmh = [20.0, 20.0, 20.0, 20.0, 20.0, 20.0]\n"));
        }
    }
    SECTION("the hover ring needs no list at all") {
        Config c;
        apply_override(c, "uav.count=8");
        apply_override(c, "trajectory.policy=hover");
        CHECK_NOTHROW(davn::pipeline::validate(c));
        CHECK(uav_count(c.params) == 8);
    }
    SECTION("in a file too, and read back from its text") {
        const auto c = parse_config("[uav]\ncount = 2\nspeeds_kmh = 10\n[trajectory]\ncenter_x_m = [0, 637]\n"
                                    "center_y_m = 0\nsemi_axis_a_m = 300\nsemi_axis_b_m = 300\nrotation_deg = 0\n",
                                    "t.toml");
        CHECK(c.params.trajectory.center_y_m == std::vector<double>{0.0, 0.0});
        const auto back = parse_config(normalised_text(c), "normalised");
        CHECK(normalised_text(back) == normalised_text(c));
        CHECK(back.params.uav.speeds_kmh == std::vector<double>{10.0, 10.0});
    }
    SECTION("a list that is no per-UAV list takes no single value") {
        CHECK_THROWS_WITH(parse_config("[trajectory]\nwaypoint_box_m = 3\n", "t.toml"),
                          Catch::Equals("wrong type for 'trajectory.waypoint_box_m' at t.toml:2:18: expected a list of "
                                        "numbers, got an integer"));
    }
}

TEST_CASE("a trajectory file's config says what flew: the file, its UAVs, no seeded policy's keys", "[pipeline][config]") {
    using Catch::Matchers::Equals;
    const std::string sha(64, 'c');
    Config c;
    davn::pipeline::fly_trajectory_file(c, "dir/mine.csv");
    davn::pipeline::validate(c);  // the report's lists are not the file's
    davn::pipeline::record_trajectory_file(c, "mine.csv", sha, 3);
    CHECK_NOTHROW(davn::pipeline::validate(c));
    const auto text = normalised_text(c);
    CHECK_THAT(text, Catch::Contains("[uav]\ncount = 3\nrange_m = 500.0\n"));
    CHECK_THAT(text, Catch::Contains("[trajectory]\npolicy = \"file\"\nfile = \"mine.csv\"\nfile_sha256 = \"" + sha +
                                     "\"\n\n[channel]"));
    CHECK_THAT(text, !Catch::Contains("speeds_kmh") && !Catch::Contains("z_min_m"));
    // The text reads back, and a replay of it needs that same file.
    auto back = parse_config(text, "normalised");
    CHECK(normalised_text(back) == text);
    CHECK_THROWS_WITH(davn::pipeline::record_trajectory_file(back, "other.csv", std::string(64, 'd'), 3),
                      Equals("invalid trajectory file for 'trajectory.file_sha256' at normalised:15:15: 'other.csv' has "
                             "sha256 " + std::string(64, 'd') + ", the config names the file of " + sha));
    CHECK_THROWS_WITH(davn::pipeline::record_trajectory_file(back, "mine.csv", sha, 4),
                      Equals("invalid value 3 for 'uav.count' at normalised:7:9: the trajectory file 'mine.csv' has 4 "
                             "UAVs"));
    // A count given on the command line must be the file's.
    Config d;
    apply_override(d, "uav.count=2");
    davn::pipeline::fly_trajectory_file(d, "mine.csv");
    CHECK_THROWS_AS(davn::pipeline::record_trajectory_file(d, "mine.csv", sha, 3), davn::UsageError);
    // Its keys apply to the file alone.
    CHECK_THROWS_WITH(parse_config("[trajectory]\nfile = \"mine.csv\"\n", "t.toml"),
                      Equals("invalid value 'mine.csv' for 'trajectory.file' at t.toml:2:8: applies to "
                             "trajectory.policy \"file\" only"));
    // A name TOML must escape is written so that it reads back.
    Config e;
    davn::pipeline::fly_trajectory_file(e, "x");
    davn::pipeline::record_trajectory_file(e, "my \"best\" \\ run.csv", sha, 1);
    CHECK(parse_config(normalised_text(e), "normalised").params.trajectory.file == "my \"best\" \\ run.csv");
}

TEST_CASE("overrides are validated together, once", "[pipeline][config]") {
    using Catch::Matchers::Equals;
    SECTION("several per-UAV lists and the count change the UAV count") {
        Config c;
        for (const char* s : {"uav.count=2", "uav.speeds_kmh=[0, 0]", "trajectory.center_x_m=[637, -637]", "trajectory.center_y_m=[0, 0]",
                              "trajectory.semi_axis_a_m=[1, 1]", "trajectory.semi_axis_b_m=[1, 1]",
                              "trajectory.rotation_deg=[0, 0]"})
            apply_override(c, s);
        CHECK_NOTHROW(davn::pipeline::validate(c));
        CHECK(davn::models::uav_count(c.params) == 2);
    }
    SECTION("a list of another length than the UAV count is named, with the key the user set") {
        Config c;
        apply_override(c, "trajectory.center_x_m=[1, 2]");
        CHECK_THROWS_WITH(davn::pipeline::validate(c),
                          Equals("invalid length 2 of 'trajectory.center_x_m' at --set trajectory.center_x_m=[1, 2]: "
                                 "must have one entry per UAV ('uav.count' = 4), or one value for all"));
        c = Config{};
        apply_override(c, "uav.count=6");
        CHECK_THROWS_WITH(davn::pipeline::validate(c),
                          Equals("invalid value 6 for 'uav.count' at --set uav.count=6: 'uav.speeds_kmh' has 4 entries: "
                                 "give it one value, or 6 (one per UAV)"));
        apply_override(c, "uav.speeds_kmh=20");
        apply_override(c, "trajectory.center_x_m=[1, 2]");
        CHECK_THROWS_WITH(davn::pipeline::validate(c),
                          Equals("invalid length 2 of 'trajectory.center_x_m' at --set trajectory.center_x_m=[1, 2]: "
                                 "must have one entry per UAV ('uav.count' = 6), or one value for all ('uav.count' set "
                                 "at --set uav.count=6)"));
        CHECK_THROWS_WITH(parse_config("[uav]\ncount = 2\nspeeds_kmh = [5, 10, 20]\n", "t.toml"),
                          Equals("invalid length 3 of 'uav.speeds_kmh' at t.toml:3:14: must have one entry per UAV "
                                 "('uav.count' = 2), or one value for all ('uav.count' set at t.toml:2:9)"));
    }
    SECTION("without uav.count, a config written before it has the UAVs of its speeds list") {
        Config c;
        apply_override(c, "uav.speeds_kmh=[5, 10]");
        CHECK(davn::models::uav_count(c.params) == 2);
        CHECK_THROWS_WITH(davn::pipeline::validate(c),
                          Equals("invalid length 2 of 'uav.speeds_kmh' (the UAV count, as no 'uav.count' is given) at "
                                 "--set uav.speeds_kmh=[5, 10]: 'trajectory.center_x_m' has 4 entries: give it one "
                                 "value, or 2 (one per UAV)"));
        apply_override(c, "uav.count=4");  // given, the count is the count, and the last set is blamed
        CHECK_THROWS_WITH(davn::pipeline::validate(c),
                          Equals("invalid value 4 for 'uav.count' at --set uav.count=4: 'uav.speeds_kmh' has 2 entries: "
                                 "give it one value, or 4 (one per UAV) ('uav.speeds_kmh' set at --set "
                                 "uav.speeds_kmh=[5, 10])"));
    }
    SECTION("a rule over two keys blames the one the user set") {
        Config c;
        apply_override(c, "trajectory.z_min_m=200");
        CHECK_THROWS_WITH(davn::pipeline::validate(c),
                          Equals("invalid value 200 for 'trajectory.z_min_m' at --set trajectory.z_min_m=200: must be "
                                 "<= 'trajectory.z_max_m' (150)"));
        c = Config{};
        apply_override(c, "trajectory.z_max_m=90");
        CHECK_THROWS_WITH(davn::pipeline::validate(c),
                          Equals("invalid value 90 for 'trajectory.z_max_m' at --set trajectory.z_max_m=90: must be >= "
                                 "'trajectory.z_min_m' (100)"));
        c = Config{};
        apply_override(c, "trajectory.z0_m=160");
        CHECK_THROWS_WITH(davn::pipeline::validate(c),
                          Equals("invalid value 160 for 'trajectory.z0_m' at --set trajectory.z0_m=160: must lie in "
                                 "['trajectory.z_min_m', 'trajectory.z_max_m'] = [100, 150]"));
        CHECK_THROWS_WITH(parse_config("[trajectory]\nz_max_m = 120\n", "t.toml"),
                          Equals("invalid value 120 for 'trajectory.z_max_m' at t.toml:2:11: must be >= "
                                 "'trajectory.z0_m' (125)"));
    }
}
