// SPDX-License-Identifier: MIT
#include "pipeline/replay.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "formats/dataset.hpp"
#include "formats/isolated.hpp"
#include "formats/trace.hpp"
#include "formats/trajectories.hpp"
#include "models/placement.hpp"
#include "models/safety.hpp"
#include "models/step.hpp"
#include "pipeline/isolated.hpp"
#include "pipeline/scenario.hpp"
#include "pipeline/score.hpp"
#include "pipeline/steps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace davn::pipeline {

std::vector<std::int32_t> collision_events_per_step(std::size_t steps, std::span<const std::int32_t> step,
                                                    std::span<const std::int32_t> collider,
                                                    std::span<const std::int32_t> victim) {
    std::vector<std::int32_t> events(steps, 0);
    std::map<std::pair<std::int32_t, std::int32_t>, std::int64_t> last_seen;
    // Rows are in time order; a pair seen at the previous step continues its event.
    for (std::size_t k = 0; k < step.size(); ++k) {
        const auto s = step[k];
        if (s < -1 || s >= static_cast<std::int64_t>(steps)) {
            continue;  // a collision at a time no recorded step has
        }
        const auto key = std::make_pair(collider[k], victim[k]);
        const auto it = last_seen.find(key);
        const bool continues = it != last_seen.end() && (it->second == s || it->second == s - 1);
        if (!continues && s >= 0) {
            ++events[static_cast<std::size_t>(s)];
        }
        last_seen[key] = s;
    }
    return events;
}

void check_step_length(const formats::TraceReader& trace, std::string_view name, double step_s) {
    const auto& info = trace.info();
    if (trace.step_count() >= 2 && (std::abs(info.step_length - step_s) > 1e-9 || !info.uniform_steps)) {
        throw Error(fmt::format("cannot replay '{}': its step is {} s{}, the configured period "
                                "scenario.step_s is {} s",
                                name, info.step_length, info.uniform_steps ? "" : " (not uniform)", step_s));
    }
}

std::vector<std::int32_t> trace_collision_events(const formats::TraceReader& trace, double step_s) {
    const auto T = trace.step_count();
    const auto& times = trace.tables().time;
    const auto& c = trace.tables().collisions;
    std::vector<std::int32_t> collision_step(c.step.begin(), c.step.end());
    for (std::size_t k = 0; k < collision_step.size(); ++k) {
        if (collision_step[k] < 0) {
            const bool just_before = T > 0 && std::abs(c.time[k] - (times[0] - step_s)) < 1e-6;
            collision_step[k] = just_before ? -1 : -2;
        }
    }
    return collision_events_per_step(T, collision_step, c.collider, c.victim);
}

StepTraffic::StepTraffic(const formats::TraceReader& trace, const models::SafetyParams& safety, double step_s)
    : m_emergency(trace.tables().vehicle_emergency), m_safety(safety), m_step_s(step_s),
      m_has_leader(trace.info().has_leader()) {}

void StepTraffic::step(std::uint64_t t, const formats::TraceRecords& rec, std::size_t first, std::size_t n) {
    m_vehicle.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
        m_vehicle[j] = static_cast<std::uint32_t>(rec.vehicle[first + j]);
    }
    if (!m_has_leader) {
        return;
    }
    m_risky.resize(n);
    m_blocking.resize(n);
    m_leader.resize(n);
    m_step_emergency.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
        m_leader[j] = rec.leader[first + j];
        m_step_emergency[j] = m_emergency[m_vehicle[j]];
    }
    const models::SafetyInput in{m_vehicle,
                                 std::span<const double>(rec.speed).subspan(first, n),
                                 m_leader,
                                 std::span<const double>(rec.leader_gap).subspan(first, n),
                                 std::span<const double>(rec.leader_speed).subspan(first, n),
                                 m_step_emergency};
    models::safety_step(static_cast<std::int64_t>(t), in, m_safety, m_step_s, m_state, m_risky, m_blocking);
}

std::span<const double> StepTraffic::risky_time_s() const noexcept {
    return m_has_leader ? std::span<const double>(m_risky) : std::span<const double>();
}
std::span<const double> StepTraffic::blocking_time_s() const noexcept {
    return m_has_leader ? std::span<const double>(m_blocking) : std::span<const double>();
}

ingest::RecordSelection replay_columns(bool has_leader) {
    ingest::RecordSelection c{};
    c.vehicle = c.x = c.y = true;
    c.speed = c.leader = c.leader_gap = c.leader_speed = has_leader;
    return c;
}

namespace {

// The replay proper, writing the dataset at `path` with `config` (whose
// policy is file when opt.trajectories names one).
ReplayResult replay_into(const ReplayOptions& opt, Config config, const std::filesystem::path& path) {
    const formats::TraceReader trace(opt.trace);
    const auto trace_name = opt.trace.filename().string();
    // The effective config over the trace's scenario (D31; trace-v1: the given one).
    const auto scenario = trace_scenario(trace, trace_name);
    if (scenario.changes_config()) {
        config = scenario_config(config, scenario);
        validate(config);
        settle_road_hover_points(config, scenario, trace);
    }
    const auto& params = config.params;

    const auto& info = trace.info();
    const auto& tables = trace.tables();
    const std::uint64_t T = trace.step_count();
    const auto& times = tables.time;
    const double step_s = params.scenario.step_s;
    check_step_length(trace, trace_name, step_s);
    const bool has_leader = info.has_leader();
    if (!has_leader) {
        warn("trace '{}' has no leader attributes: risky and blocking times are NaN", trace_name);
    }

    const auto collisions = trace_collision_events(trace, step_s);

    // The UAVs: a trajectory file, or the config's policy (D28, D29).
    std::unique_ptr<models::Placement> placement;
    std::string source = fmt::format("policy {}", models::to_string(params.trajectory.policy));
    if (!opt.trajectories.empty()) {
        auto file = formats::read_trajectories(opt.trajectories, times, step_s);
        source = fmt::format("file {} sha256 {}", file.name, file.sha256);
        // The stored config says what flew: this file, its count of UAVs.
        record_trajectory_file(config, file.name, file.sha256, file.positions.uavs);
        validate(config);
        placement = models::replay_positions(std::move(file.positions), params);
    } else {
        placement = models::make_placement(params, config.seed, T);
    }
    const auto U = placement->uavs();

    formats::DatasetInfo prov;
    prov.config = normalised_text(config);
    prov.seed = config.seed;
    prov.trace_content_hash = info.content_hash;
    prov.trace_sources = info.source_lines();
    prov.trace_truncated = info.truncated;
    prov.sumo_version = info.source.sumo_version;
    prov.step_length = step_s;
    prov.leader_attributes = has_leader;
    prov.trajectory_source = source;
    prov.traffic = info.traffic;

    formats::DatasetWriter writer(path, prov, {U, opt.per_vehicle, opt.on_chunk});

    // Buffers reused for every step.
    StepTraffic traffic(trace, params.safety, step_s);
    models::UavStates uav;
    models::StepResult result;

    Progress progress("replay", static_cast<double>(T), "steps");
    ReplayResult rr;
    std::vector<std::uint64_t> served(U, 0);
    const auto on_step = [&](std::uint64_t t, const formats::TraceRecords& rec, std::size_t first, std::size_t n) {
        traffic.step(t, rec, first, n);
        models::StepInput in;
        in.vehicle_x_m = std::span<const double>(rec.x).subspan(first, n);
        in.vehicle_y_m = std::span<const double>(rec.y).subspan(first, n);
        placement->next(t, in.vehicle_x_m, in.vehicle_y_m, uav);
        in.uav_x_m = uav.x_m;
        in.uav_y_m = uav.y_m;
        in.uav_z_m = uav.z_m;
        in.move_energy_j = uav.move_energy_j;
        in.risky_time_s = traffic.risky_time_s();
        in.blocking_time_s = traffic.blocking_time_s();
        models::evaluate_step(params, in, result);
        for (std::size_t i = 0; i < U; ++i) served[i] += result.vehicles[i];
        writer.add_step(times[t], {uav.x_m, uav.y_m, uav.z_m, uav.heading}, result, collisions[t],
                        static_cast<std::uint32_t>(n), traffic.vehicle(), traffic.risky_time_s(),
                        traffic.blocking_time_s());
        rr.collisions += static_cast<std::uint64_t>(collisions[t]);
        rr.records += n;
    };
    for_each_step(trace, replay_columns(has_leader), on_step, [&](std::uint64_t done) {
        if (opt.progress) progress.update(static_cast<double>(done));
    });
    writer.finish();
    if (opt.progress) {
        progress.finish();
    }
    if (const auto idle = idle_uavs(served); !idle.empty()) {
        warn("{}", idle_uavs_note(idle));
    }
    rr.steps = T;
    return rr;
}

} // namespace

ReplayResult replay(const ReplayOptions& opt) {
    auto config = opt.config;
    const bool from_file = config.params.trajectory.policy == models::Policy::file;
    if (!opt.trajectories.empty() && !from_file) {
        fly_trajectory_file(config, opt.trajectories.string());
    }
    if (opt.trajectories.empty() && from_file) {
        const auto& sha = config.params.trajectory.file_sha256;
        config_error(config, "trajectory.policy", "cannot replay trajectory.policy \"file\"",
                     fmt::format("its positions come with a trajectory file: give --trajectories FILE{}",
                                 sha.empty() ? std::string() : fmt::format(" (the file of sha256 {})", sha)));
    }
    validate_for_trace(config, [&] { return read_trace_scenario(opt.trace); });
    AtomicOutput out(opt.output, opt.force);
    // The trace is read in a child process: HDF5 can crash on a damaged
    // file, and then the child's end is an error naming the trace.
    const auto result = read_isolated_json(opt.trace, [&] {
        const auto r = replay_into(opt, config, out.temp_path());
        return nlohmann::json{{"steps", r.steps}, {"records", r.records}, {"collisions", r.collisions}};
    });
    ReplayResult rr;
    rr.steps = result_field<std::uint64_t>(result, "steps", opt.trace);
    rr.records = result_field<std::uint64_t>(result, "records", opt.trace);
    rr.collisions = result_field<std::uint64_t>(result, "collisions", opt.trace);
    out.commit();
    return rr;
}

} // namespace davn::pipeline
