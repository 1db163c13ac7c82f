// SPDX-License-Identifier: MIT
#include "common/error.hpp"
#include "models/params.hpp"

#include <catch2/catch.hpp>

using namespace davn::models;

TEST_CASE("default parameters are the report's and validate", "[models][params]") {
    Params p;
    REQUIRE_NOTHROW(validate(p));
    CHECK(uav_count(p) == 4); // D4: four UAVs
    CHECK(p.uav.range_m == 500.0);   // D8
    CHECK(p.channel.interference == Interference::all); // D13
    CHECK(p.queue.discipline == QueueDiscipline::preemptive); // D21
    CHECK(p.queue.service == ServiceModel::soc); // D19
}

TEST_CASE("validation names the offending key", "[models][params]") {
    Params p;
    SECTION("negative range") {
        p.uav.range_m = -3;
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid value -3 for 'uav.range_m': must be > 0"));
    }
    SECTION("per-UAV vector of another length, said from both sides") {
        p.trajectory.rotation_deg = {0, 90, 0};
        try {
            validate(p);
            FAIL("no error");
        } catch (const ParamError& e) {
            CHECK(std::string(e.what()) == "invalid length 3 of 'trajectory.rotation_deg': must have one entry per UAV "
                                           "('uav.count' = 4), or one value for all");
            REQUIRE(e.other().has_value());
            CHECK(e.other()->key == "uav.count");
            CHECK(e.other()->head == "invalid value 4 for 'uav.count'");
            CHECK(e.other()->rule == "'trajectory.rotation_deg' has 3 entries: give it one value, or 4 (one per UAV)");
        }
    }
    SECTION("element of a per-UAV vector") {
        p.uav.speeds_kmh[2] = -1;
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid value -1 for 'uav.speeds_kmh[2]': must be >= 0"));
    }
    SECTION("start height outside Z") {
        p.trajectory.z0_m = 99;
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid value 99 for 'trajectory.z0_m': must lie in "
                                            "['trajectory.z_min_m', 'trajectory.z_max_m'] = [100, 150]"));
    }
    SECTION("probability") {
        p.trajectory.p_up = 1.5;
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid value 1.5 for 'trajectory.p_up': must be in [0, 1]"));
    }
    SECTION("a rule over two keys says it from both sides") {
        p.trajectory.z_min_m = 200;
        try {
            validate(p);
            FAIL("no error");
        } catch (const ParamError& e) {
            CHECK(e.side().key == "trajectory.z_max_m");
            CHECK(std::string(e.what()) == "invalid value 150 for 'trajectory.z_max_m': must be >= 'trajectory.z_min_m' (200)");
            REQUIRE(e.other().has_value());
            CHECK(e.other()->key == "trajectory.z_min_m");
            CHECK(e.other()->rule == "must be <= 'trajectory.z_max_m' (150)");
        }
    }
    SECTION("no UAV, or more than 64") {
        p.uav.count = 0;
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid value 0 for 'uav.count': must be in [1, 64]"));
        p.uav.count = 65;
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid value 65 for 'uav.count': must be in [1, 64]"));
    }
    SECTION("five UAVs when every vector has five entries") {
        p.uav.count = 5;
        for (auto* v : {&p.uav.speeds_kmh, &p.trajectory.center_x_m, &p.trajectory.center_y_m,
                        &p.trajectory.semi_axis_a_m, &p.trajectory.semi_axis_b_m, &p.trajectory.rotation_deg})
            v->push_back(v->back());
        CHECK_NOTHROW(validate(p));
        CHECK(uav_count(p) == 5);
    }
    SECTION("a policy needs only the per-UAV lists it reads (D28, D29)") {
        p.uav.count = 8;  // the report's lists keep their 4 entries
        p.trajectory.policy = Policy::hover;
        CHECK_NOTHROW(validate(p));  // the ring at 360 i / 8 degrees; no speed is read
        p.trajectory.policy = Policy::random_waypoint;
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid length 4 of 'uav.speeds_kmh': must have one entry per UAV "
                                            "('uav.count' = 8), or one value for all"));
        p.trajectory.policy = Policy::file;
        CHECK_NOTHROW(validate(p));  // a file brings its positions
    }
    SECTION("the trajectory file's keys apply to policy file alone") {
        p.trajectory.file = "mine.csv";
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid value 'mine.csv' for 'trajectory.file': applies to "
                                            "trajectory.policy \"file\" only"));
        p.trajectory.policy = Policy::file;
        CHECK_NOTHROW(validate(p));
        p.trajectory.file_sha256 = "ABC";
        CHECK_THROWS_MATCHES(validate(p), davn::UsageError,
                             Catch::Message("invalid value 'ABC' for 'trajectory.file_sha256': must be 64 lower-case "
                                            "hex digits (sha256sum's)"));
        p.trajectory.file_sha256 = std::string(64, 'a');
        CHECK_NOTHROW(validate(p));
    }
}

TEST_CASE("enum words round-trip and bad words are refused", "[models][params]") {
    CHECK(parse_interference("none") == Interference::none);
    CHECK(to_string(parse_interference("all")) == "all");
    CHECK(parse_queue_discipline("nonpreemptive") == QueueDiscipline::nonpreemptive);
    CHECK(to_string(QueueDiscipline::preemptive) == "preemptive");
    CHECK(parse_service_model("rate") == ServiceModel::rate);
    CHECK(to_string(ServiceModel::soc) == "soc");
    CHECK_THROWS_MATCHES(parse_service_model("fast"), davn::UsageError,
                         Catch::Message("invalid value 'fast' for 'queue.service': must be \"soc\" or \"rate\""));
    CHECK_THROWS_MATCHES(parse_interference("some"), davn::UsageError,
                         Catch::Message("invalid value 'some' for 'channel.interference': must be \"all\" or \"none\""));
    // The word lists are the words parse_* take, in declaration order.
    for (const auto& w : interference_words()) CHECK(to_string(parse_interference(w)) == w);
    for (const auto& w : queue_discipline_words()) CHECK(to_string(parse_queue_discipline(w)) == w);
    for (const auto& w : service_model_words()) CHECK(to_string(parse_service_model(w)) == w);
    for (const auto& w : policy_words()) CHECK(to_string(parse_policy(w)) == w);
    CHECK(policy_words().size() == 5);  // report, hover, random-waypoint, greedy (D29) and file (D28)
    CHECK(to_string(parse_policy("file")) == "file");
}
