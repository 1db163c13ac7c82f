// SPDX-License-Identifier: MIT
// D31 (pipeline/scenario.hpp): a trace's scenario in its replay's config.
// The trace-v2 writer is not here yet, so a road is given to the layering
// and to the placements directly, and the scenario's replay defaults as the
// fragment's text; trace-v1 is the SUMO fixture (and the golden dumps,
// tests/pipeline/golden.cpp, prove its datasets unchanged).
#include "pipeline/scenario.hpp"

#include "common/error.hpp"
#include "models/placement.hpp"
#include "models/step.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

using namespace davn::pipeline;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::WithinAbs;

namespace {

// What the ring scenario's author writes (D1, D4, D29: the defaults).
const char* const ring_fragment = "[trajectory]\n"
                                  "policy = \"report\"\n"
                                  "center_x_m = [0.0, 637.0, 0.0, -637.0]\n"
                                  "center_y_m = [637.0, 0.0, -637.0, 0.0]\n"
                                  "semi_axis_a_m = [637.0, 637.0, 637.0, 637.0]\n"
                                  "semi_axis_b_m = [318.5, 318.5, 318.5, 318.5]\n"
                                  "hover_ring_radius_m = 637.0\n"
                                  "waypoint_box_m = [-700.0, 700.0, -700.0, 700.0]\n";

// A straight east-west road of 2 km, one edge of two lanes: its network's
// boundary has no height.
davn::Road straight_road() {
    davn::Road road;
    for (int index = 0; index < 2; ++index) {
        davn::RoadLane lane;
        lane.id = fmt::format("e_{}", index);
        lane.edge = "e";
        lane.index = index;
        lane.length_m = 2000.0;
        lane.x_m = {0.0, 2000.0};
        lane.y_m = {index * 3.2, index * 3.2};
        road.lanes.push_back(lane);
    }
    road.area = {0.0, 0.0, 2000.0, 3.2};
    return road;
}

TraceScenario scenario_of(const davn::Road& road, std::string fragment = {}) {
    TraceScenario s;
    s.trace = "road.h5";
    s.area = road.area;
    s.has_lanes = !road.lanes.empty();
    s.replay_defaults = std::move(fragment);
    return s;
}

Config user(std::initializer_list<const char*> sets) {
    Config c;
    for (const auto* s : sets) apply_override(c, s);
    return c;
}

// The effective config over a road, hover points settled from its samples.
Config effective(const Config& u, const davn::Road& road, std::string fragment = {}) {
    const auto s = scenario_of(road, std::move(fragment));
    auto c = scenario_config(u, s);
    validate(c);
    if (needs_road_hover_points(c, s)) {
        set_road_hover_points(c, s, davn::models::road_sample_points(road));
    }
    return c;
}

// Vehicles every 20 m on both lanes of the straight road.
struct Vehicles {
    std::vector<double> x, y;
};
Vehicles along_the_road() {
    Vehicles v;
    for (int k = 0; k <= 100; ++k) {
        for (const double y : {0.0, 3.2}) {
            v.x.push_back(20.0 * k);
            v.y.push_back(y);
        }
    }
    return v;
}

} // namespace

TEST_CASE("a trace-v1 keeps the user's config exactly", "[pipeline][scenario]") {
    // The released trace-v1 file: no road, no scenario.
    const auto trace = davn::test::source_dir() / "tests/formats/released/trace-v1.h5";
    const auto s = read_trace_scenario(trace);
    CHECK(s.trace == "trace-v1.h5");
    CHECK_FALSE(s.area.has_value());
    CHECK(s.replay_defaults.empty());
    CHECK_FALSE(s.changes_config());
    const auto u = user({"trajectory.policy=hover", "uav.range_m=300"});
    const auto c = scenario_config(u, s);
    CHECK(normalised_text(c) == normalised_text(u));
    CHECK_FALSE(needs_road_hover_points(c, s));
}

TEST_CASE("the ring's replay defaults give the report's config, byte for byte", "[pipeline][scenario]") {
    davn::Road ring;
    ring.area = {-640.0, -640.0, 640.0, 640.0};
    ring.lanes.push_back(straight_road().lanes[0]);  // the lanes do not matter here
    for (const auto& sets : std::vector<std::vector<const char*>>{
             {}, {"trajectory.policy=hover"}, {"trajectory.policy=random-waypoint"}, {"trajectory.policy=greedy"},
             {"trajectory.policy=hover", "uav.count=8", "uav.speeds_kmh=10"}, {"trajectory.rotation_deg=[0, 90, 0, 90]"}}) {
        Config u;
        for (const auto* s : sets) apply_override(u, s);
        INFO(normalised_text(u));
        const auto c = effective(u, ring, ring_fragment);
        CHECK(normalised_text(c) == normalised_text(u));
    }
}

TEST_CASE("hover over a straight 2 km road: k-means points on the road, each serving", "[pipeline][scenario]") {
    const auto road = straight_road();
    const auto c = effective(Config{}, road);
    const auto& t = c.params.trajectory;
    CHECK(t.policy == davn::models::Policy::hover);  // a trace-v2's default without the scenario's
    // The box is the road's area, flat or not (D31).
    CHECK(t.waypoint_box_m == std::vector<double>{0.0, 2000.0, 0.0, 3.2});
    REQUIRE(t.hover_x_m.size() == 4);
    REQUIRE(t.hover_y_m.size() == 4);
    // The samples lie on lane e_0 (y = 0), every 10 m: their 4-means lie on
    // it too, one in each quarter (Lloyd stops at a fixed point of the
    // discrete samples near the quarters' middles, 250, 750, 1250, 1750 m:
    // with seed 1, 235, 725, 1230 and 1745 m after 16 iterations).
    auto xs = t.hover_x_m;
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK_THAT(xs[i], WithinAbs(250.0 + 500.0 * static_cast<double>(i), 250.0));
        CHECK_THAT(t.hover_y_m[i], WithinAbs(0.0, 0.0));
    }
    // The dataset's config says them, with the place they came from.
    CHECK_THAT(normalised_text(c), Contains(fmt::format("hover_x_m = {}", value_text(c, "trajectory.hover_x_m"))));
    CHECK(find_setting(c, "trajectory.hover_x_m")->place == "the road of 'road.h5' (D31)");
    // Another seed draws another seeding, from the geometry stream (D7).
    auto seeded = Config{};
    seeded.seed = 7;
    CHECK(effective(seeded, road).params.trajectory.hover_x_m.size() == 4);

    const auto placement = davn::models::make_placement(c.params, c.seed, 3);
    davn::models::UavStates uav;
    const auto v = along_the_road();
    placement->next(0, v.x, v.y, uav);
    davn::models::StepInput in;
    in.vehicle_x_m = v.x;
    in.vehicle_y_m = v.y;
    in.uav_x_m = uav.x_m;
    in.uav_y_m = uav.y_m;
    in.uav_z_m = uav.z_m;
    in.move_energy_j = uav.move_energy_j;
    davn::models::StepResult result;
    davn::models::evaluate_step(c.params, in, result);
    for (std::size_t i = 0; i < 4; ++i) {
        INFO("UAV " << i + 1);
        CHECK(uav.z_m[i] == 125.0);
        CHECK(result.vehicles[i] > 0);
    }
    CHECK(result.uncovered == 0);

    SECTION("more UAVs, the count the user gives") {
        const auto eight = effective(user({"uav.count=8", "uav.speeds_kmh=10"}), road);
        CHECK(eight.params.trajectory.hover_x_m.size() == 8);
    }
    SECTION("greedy starts from them") {
        const auto g = effective(user({"trajectory.policy=greedy"}), road);
        CHECK(g.params.trajectory.hover_x_m == t.hover_x_m);
        const auto p = davn::models::make_placement(g.params, g.seed, 3);
        p->next(0, v.x, v.y, uav);
        for (std::size_t i = 0; i < 4; ++i) CHECK_THAT(uav.x_m[i], WithinAbs(t.hover_x_m[i], 0.0));
    }
    SECTION("points the user or the scenario gives are kept") {
        const auto given = effective(user({"trajectory.hover_x_m=[1, 2, 3, 4]", "trajectory.hover_y_m=0"}), road);
        CHECK(given.params.trajectory.hover_x_m == std::vector<double>{1, 2, 3, 4});
        const auto ring = effective(Config{}, road, "[trajectory]\nhover_ring_radius_m = 500.0\n");
        CHECK(ring.params.trajectory.hover_x_m.empty());  // the ring of the scenario
    }
}

TEST_CASE("hover over a road without lanes: k-means over the cells its vehicles visited", "[pipeline][scenario]") {
    davn::Road road;
    road.area = {0.0, -1.6, 1000.0, 1.6};
    road.area_source = davn::Road::AreaSource::vehicles;
    const auto s = scenario_of(road);
    CHECK_FALSE(s.has_lanes);
    auto c = scenario_config(Config{}, s);
    REQUIRE(needs_road_hover_points(c, s));
    davn::models::VisitedCells cells(road.area);
    std::vector<double> x, y;
    for (int k = 0; k <= 500; ++k) {
        x.push_back(2.0 * k);
        y.push_back(k % 2 == 0 ? -1.6 : 1.6);
    }
    cells.add(x, y);
    set_road_hover_points(c, s, cells.points());
    validate(c);
    auto xs = c.params.trajectory.hover_x_m;
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK_THAT(xs[i], WithinAbs(125.0 + 250.0 * static_cast<double>(i), 125.0));  // one per quarter
        CHECK_THAT(c.params.trajectory.hover_y_m[i], WithinAbs(0.0, 5.0));  // cells' centres at y = -5 and 5
    }
    CHECK_THROWS_WITH(set_road_hover_points(c, s, {}),
                      Equals("cannot place hover points over 'road.h5': its road has no lane and it records no "
                             "vehicle position; give trajectory.hover_x_m and hover_y_m"));
}

TEST_CASE("random waypoints stay within the road's area", "[pipeline][scenario]") {
    auto road = straight_road();
    road.area = {100.0, -50.0, 900.0, 300.0};
    const auto c = effective(user({"trajectory.policy=random-waypoint"}), road);
    CHECK(c.params.trajectory.waypoint_box_m == std::vector<double>{100.0, 900.0, -50.0, 300.0});
    const auto placement = davn::models::make_placement(c.params, c.seed, 5000);
    davn::models::UavStates uav;
    double x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
    for (std::uint64_t t = 0; t < 5000; ++t) {
        placement->next(t, {}, {}, uav);
        for (std::size_t i = 0; i < uav.size(); ++i) {
            x_min = std::min(x_min, uav.x_m[i]);
            x_max = std::max(x_max, uav.x_m[i]);
            y_min = std::min(y_min, uav.y_m[i]);
            y_max = std::max(y_max, uav.y_m[i]);
        }
    }
    CHECK(x_min >= 100.0);
    CHECK(x_max <= 900.0);
    CHECK(y_min >= -50.0);
    CHECK(y_max <= 300.0);
    CHECK(x_max - x_min > 400.0);  // and they do fly across it
}

TEST_CASE("report needs the scenario's ellipses, or the user's", "[pipeline][scenario][errors]") {
    const auto road = straight_road();
    const auto s = scenario_of(road);
    try {
        (void)scenario_config(user({"trajectory.policy=report"}), s);
        FAIL("report was accepted");
    } catch (const davn::UsageError& e) {  // the command line's: exit status 2
        CHECK_THAT(e.what(), Equals("cannot fly trajectory.policy \"report\" over 'road.h5' at --set "
                                    "trajectory.policy=report: it needs the scenario's ellipses, which this trace's "
                                    "scenario does not define: use \"hover\", \"random-waypoint\" or \"greedy\", or "
                                    "give the ellipses' trajectory.center_x_m, center_y_m, semi_axis_a_m and "
                                    "semi_axis_b_m"));
    }
    // The scenario's own report without ellipses: its author's mistake, in the trace.
    try {
        (void)scenario_config(Config{}, scenario_of(road, "[trajectory]\npolicy = \"report\"\n"));
        FAIL("report was accepted");
    } catch (const davn::UsageError&) {
        FAIL("a trace's mistake is no usage error");
    } catch (const davn::Error& e) {
        CHECK_THAT(e.what(), Contains("over 'road.h5' at road.h5:traffic_scenario_replay:2:10: it needs the "
                                      "scenario's ellipses"));
    }
    CHECK_THROWS_WITH(scenario_config(user({"trajectory.policy=report", "trajectory.center_x_m=0"}), s),
                      Contains("its ellipses need 'trajectory.center_y_m', 'trajectory.semi_axis_a_m' and "
                               "'trajectory.semi_axis_b_m' too, which neither this trace's scenario nor the config "
                               "gives: give them, or use \"hover\", \"random-waypoint\" or \"greedy\""));
    // Accepted with the scenario's ellipses, or with the user's.
    CHECK(effective(Config{}, road, ring_fragment).params.trajectory.policy == davn::models::Policy::report);
    const auto mine = user({"trajectory.policy=report", "trajectory.center_x_m=0", "trajectory.center_y_m=0",
                            "trajectory.semi_axis_a_m=900", "trajectory.semi_axis_b_m=50"});
    const auto c = effective(mine, road);
    CHECK(c.params.trajectory.semi_axis_a_m == std::vector<double>(4, 900.0));
    // A trace-v1 has the report's ellipses as always.
    CHECK_NOTHROW(scenario_config(user({"trajectory.policy=report"}), TraceScenario{"t.h5", {}, false, {}}));
}

TEST_CASE("layers: defaults, the road, the scenario's fragment, then the user", "[pipeline][scenario]") {
    const auto road = straight_road();
    const std::string fragment = "[uav]\nrange_m = 300.0\n\n[trajectory]\npolicy = \"random-waypoint\"\n";
    auto c = effective(Config{}, road, fragment);
    CHECK(c.params.uav.range_m == 300.0);
    CHECK(c.params.trajectory.policy == davn::models::Policy::random_waypoint);
    c = effective(user({"uav.range_m=400", "seed=9"}), road, fragment);
    CHECK(c.params.uav.range_m == 400.0);
    CHECK(c.seed == 9);
    CHECK(c.params.trajectory.policy == davn::models::Policy::random_waypoint);
    c = effective(user({"trajectory.policy=hover"}), road, fragment);
    CHECK(c.params.trajectory.hover_x_m.size() == 4);
    // A per-UAV value the user gives once holds for the count the scenario gives.
    c = effective(user({"uav.speeds_kmh=12"}), road, "[uav]\ncount = 6\n");
    CHECK(c.params.uav.speeds_kmh == std::vector<double>(6, 12.0));
    CHECK(c.params.trajectory.hover_x_m.size() == 6);
}

TEST_CASE("a config invalid alone may be valid over the trace's scenario", "[pipeline][scenario][errors]") {
    const auto road = straight_road();
    const auto eight = user({"uav.count=8", "uav.speeds_kmh=10"});  // the report's four ellipses: invalid alone
    const std::string alone = "invalid value 8 for 'uav.count' at --set uav.count=8: 'trajectory.center_x_m' has 4 "
                              "entries: give it one value, or 8 (one per UAV)";
    CHECK_THROWS_WITH(validate(eight), Equals(alone));
    CHECK_NOTHROW(validate_for_trace(eight, [&] { return scenario_of(road); }));
    // A trace-v1 changes nothing: the config's error, and before the trace's own.
    CHECK_THROWS_WITH(validate_for_trace(eight, [] { return TraceScenario{"t.h5", {}, false, {}}; }), Equals(alone));
    CHECK_THROWS_WITH(validate_for_trace(eight, []() -> TraceScenario { throw davn::Error("cannot open 't.h5'"); }),
                      Equals(alone));
    int reads = 0;
    CHECK_NOTHROW(validate_for_trace(Config{}, [&] {
        ++reads;
        return scenario_of(road);
    }));
    CHECK(reads == 0);  // a valid config needs no look at the trace here
}

TEST_CASE("the scenario's fragment: its errors name the trace and the attribute", "[pipeline][scenario][errors]") {
    const auto road = straight_road();
    const auto fails = [&](const std::string& fragment) {
        try {
            validate(scenario_config(Config{}, scenario_of(road, fragment)));
        } catch (const davn::UsageError& e) {
            FAIL("a trace's mistake is no usage error: " << e.what());
        } catch (const davn::Error& e) {
            return std::string(e.what());
        }
        FAIL("accepted: " << fragment);
        return std::string();
    };
    CHECK_THAT(fails("[trajectory]\npolicyy = \"hover\"\n"),
               Equals("unknown config key 'trajectory.policyy' at road.h5:traffic_scenario_replay:2:1; did you mean "
                      "'trajectory.policy'?"));
    CHECK_THAT(fails("[uav\n"), Contains("cannot parse road.h5:traffic_scenario_replay:1:"));
    CHECK_THAT(fails("[uav]\nrange_m = -1.0\n"),
               Equals("invalid value -1 for 'uav.range_m' at road.h5:traffic_scenario_replay:2:11: must be > 0"));
    CHECK_THAT(fails("seed = 3\n"),
               Equals("'seed' at road.h5:traffic_scenario_replay:1:8 cannot be a scenario's replay default: the "
                      "dataset seed is the replay's (its config's seed, or --seed)"));
    CHECK_THAT(fails("[trajectory]\npolicy = \"file\"\n"),
               Contains("trajectory.policy \"file\" at road.h5:traffic_scenario_replay:2:10 cannot be a scenario's "
                        "replay default"));
    CHECK_THAT(fails("[traffic]\ndensity = 10\n"), Contains("at road.h5:traffic_scenario_replay:2:1 is a traffic "
                                                            "parameter, not a replay one"));
}
