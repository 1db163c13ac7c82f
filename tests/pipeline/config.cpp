// SPDX-License-Identifier: MIT
#include "pipeline/config.hpp"

#include "common/error.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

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
        CHECK_THAT(text, Catch::Contains(leaf + " = "));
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
    SECTION("unknown key") {
        CHECK_THROWS_WITH(parse_config("[uav]\nrange = 4\n", "t.toml"), Equals("unknown config key 'uav.range' at t.toml:2:1"));
    }
    SECTION("unknown table") {
        CHECK_THROWS_WITH(parse_config("[uavs]\nrange_m = 4\n", "t.toml"),
                          Equals("unknown config key 'uavs.range_m' at t.toml:2:1"));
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
    SECTION("bad enum word") {
        CHECK_THROWS_WITH(parse_config("[channel]\ninterference = \"some\"\n", "t.toml"),
                          Equals("invalid value 'some' for 'channel.interference': must be \"all\" or \"none\""));
    }
    SECTION("out-of-range value") {
        CHECK_THROWS_WITH(parse_config("[uav]\nrange_m = -3\n", "t.toml"), Catch::Contains("'uav.range_m'"));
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
        CHECK_THROWS_WITH(apply_override(c, "uav.nope=1"), Equals("unknown config key 'uav.nope' in --set uav.nope=1"));
        CHECK_THROWS_WITH(apply_override(c, "uav.range_m=far"),
                          Catch::StartsWith("wrong type for 'uav.range_m' at --set uav.range_m=far"));
    }
    SECTION("every error is a usage error (exit 2)") {
        CHECK_THROWS_AS(parse_config("[uav]\nrange = 4\n", "t.toml"), davn::UsageError);
    }
}
