// SPDX-License-Identifier: MIT
#pragma once

// A trace's scenario in its replay's config (D31). The effective config of
// a replay is, layer over layer:
//   1. the built-in defaults (models::Params, data/configs/report.toml);
//   2. trace-v2 only, the road's defaults: trajectory.policy "hover" and
//      trajectory.waypoint_box_m the road's area;
//   3. the scenario's replay defaults, the TOML fragment its author wrote,
//      which `davn traffic` records in the trace as the run record's
//      traffic_scenario_replay (absent or empty: none);
//   4. every key the user set (--config, --set, --seed, --trajectories).
// Then, for hover and greedy over a trace-v2 whose hover points no layer
// gives (trajectory.hover_x_m/_y_m, or the ring's hover_ring_radius_m), the
// k-means points of its road (models/geometry.hpp) become
// trajectory.hover_x_m/_y_m; and trajectory.policy "report" needs its
// ellipses from layer 3 or 4. A trace-v1 (no road, no fragment) keeps the
// user's config exactly, as before.

#include "common/road.hpp"
#include "formats/trace.hpp"
#include "models/geometry.hpp"
#include "pipeline/config.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace davn::pipeline {

// The run record's attribute with the scenario's replay defaults.
inline constexpr std::string_view scenario_replay_attribute = "traffic_scenario_replay";

// What a trace says about its scenario, for its replay's config.
struct TraceScenario {
    std::string trace;            // the trace's file name, for messages
    std::optional<Area> area;     // the road's area: trace-v2 only
    bool has_lanes = false;       // the road has lanes (its area is the network's)
    std::string replay_defaults;  // traffic_scenario_replay, "" when none

    // Whether the scenario can change a config at all (trace-v1: no).
    bool changes_config() const noexcept { return area.has_value() || !replay_defaults.empty(); }
};

// The scenario of an open trace (`name` its file name); davn::Error when
// traffic_scenario_replay is not a string.
TraceScenario trace_scenario(const formats::TraceReader& trace, std::string_view name);
// The same, read in a child process (formats::read_isolated).
TraceScenario read_trace_scenario(const std::filesystem::path& trace);

// Layers 1 to 4 over `user` (its Config::set_at are layer 4), not yet
// validated; `user` itself when !scenario.changes_config(). Errors of the
// fragment (its TOML, an unknown key, a seed: the dataset seed is the
// replay's) name the trace and the attribute ("trace.h5:
// traffic_scenario_replay:2:1"), and so do validate()'s for its keys; a
// "report" without ellipses is refused naming the policies that apply.
Config scenario_config(const Config& user, const TraceScenario& scenario);

// Validates `user` as the config of a replay over a trace. An invalid
// config is told as it is, before anything about the trace (as for every
// trace-v1), unless the trace's scenario, then read by `read_scenario`,
// gives a valid effective config.
void validate_for_trace(const Config& user, const std::function<TraceScenario()>& read_scenario);

// Whether `config` (effective, layers 1 to 4) flies hover points that it
// does not give, over the road of `scenario` (a trace-v2).
bool needs_road_hover_points(const Config& config, const TraceScenario& scenario);

// D31: sets trajectory.hover_x_m/_y_m to road_hover_points(samples,
// uav.count, seed), placed at "the road of 'TRACE' (D31)". davn::Error
// naming the trace when there is no sample point.
void set_road_hover_points(Config& config, const TraceScenario& scenario, const models::Points& samples);

// The sample points of a trace's road: its lanes' (road_sample_points), or
// without lanes the cells its vehicles visited over all its steps
// (models::VisitedCells over the road's area), read from `trace`.
models::Points road_samples(const formats::TraceReader& trace);

// needs_road_hover_points, then set_road_hover_points with the trace's
// road_samples; nothing otherwise. Returns whether it set them.
bool settle_road_hover_points(Config& config, const TraceScenario& scenario, const formats::TraceReader& trace);

} // namespace davn::pipeline
