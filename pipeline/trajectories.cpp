// SPDX-License-Identifier: MIT
#include "pipeline/trajectories.hpp"

#include "formats/isolated.hpp"
#include "formats/trace.hpp"
#include "formats/trajectories.hpp"
#include "models/placement.hpp"
#include "pipeline/isolated.hpp"
#include "pipeline/scenario.hpp"
#include "pipeline/steps.hpp"

#include <fmt/format.h>

#include <string>

namespace davn::pipeline {

TrajectoryExportResult export_trajectories(const TrajectoryExport& o) {
    if (o.config.params.trajectory.policy == models::Policy::file) {
        config_error(o.config, "trajectory.policy", "cannot write the positions of trajectory.policy \"file\"",
                     "they are a trajectory file's already; give a seeded policy (report, hover, random-waypoint, "
                     "greedy)");
    }
    validate_for_trace(o.config, [&] { return read_trace_scenario(o.trace); });
    const auto result = read_isolated_json(o.trace, [&] {
        const formats::TraceReader trace(o.trace);
        // The effective config over the trace's scenario, as the replay's (D31).
        auto config = o.config;
        const auto scenario = trace_scenario(trace, o.trace.filename().string());
        if (scenario.changes_config()) {
            config = scenario_config(config, scenario);
            validate(config);
            settle_road_hover_points(config, scenario, trace);
        }
        const auto& params = config.params;
        const auto T = trace.step_count();
        auto placement = models::make_placement(params, config.seed, T);
        models::Positions pos;
        pos.uavs = placement->uavs();
        models::UavStates now;
        // Only the traffic-aware policy looks at the vehicles.
        ingest::RecordSelection columns{};
        columns.x = columns.y = params.trajectory.policy == models::Policy::greedy;
        for_each_step(trace, columns, [&](std::uint64_t t, const formats::TraceRecords& rec, std::size_t first,
                                          std::size_t n) {
            const auto vx = rec.x.empty() ? std::span<const double>() : std::span<const double>(rec.x).subspan(first, n);
            const auto vy = rec.y.empty() ? std::span<const double>() : std::span<const double>(rec.y).subspan(first, n);
            placement->next(t, vx, vy, now);
            pos.x_m.insert(pos.x_m.end(), now.x_m.begin(), now.x_m.end());
            pos.y_m.insert(pos.y_m.end(), now.y_m.begin(), now.y_m.end());
            pos.z_m.insert(pos.z_m.end(), now.z_m.begin(), now.z_m.end());
        });
        formats::write_trajectories(o.output, trace.tables().time, pos, o.force);
        return nlohmann::json{{"uavs", pos.uavs}, {"policy", models::to_string(params.trajectory.policy)}};
    });
    return {result_field<std::size_t>(result, "uavs", o.trace),
            models::parse_policy(result_field<std::string>(result, "policy", o.trace))};
}

} // namespace davn::pipeline
