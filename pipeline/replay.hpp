// SPDX-License-Identifier: MIT
#pragma once

// Deterministic replay of a trace against the UAVs (report Algorithm 2):
// every step, the UAV positions from the trajectory models, coverage and
// serving UAV, the per-UAV observation and the step's collisions, written
// as a dataset (formats/dataset.hpp).
//
// The output depends on the trace content, the effective config and the
// seed only (and on the build, recorded as provenance).

#include "formats/trace.hpp"
#include "ingest/records.hpp"
#include "models/safety.hpp"
#include "pipeline/config.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace davn::pipeline {

struct ReplayOptions {
    std::filesystem::path trace;
    std::filesystem::path output;
    // A trajectory file (formats/trajectories.hpp), whose UAVs then fly as
    // trajectory.policy "file" (D28); empty: the config's policy, which may
    // not be "file".
    std::filesystem::path trajectories;
    // The user's config: the replay layers it over the trace's scenario
    // (D31, pipeline/scenario.hpp; a trace-v1's is this config) and
    // validates the result.
    Config config;
    bool per_vehicle = false;
    bool force = false;   // replace an existing output
    bool progress = true; // progress on stderr
    // Called after each chunk of steps reaches the file (see DatasetWriterOptions).
    std::function<void(std::uint64_t steps)> on_chunk;
};

struct ReplayResult {
    std::uint64_t steps = 0;
    std::uint64_t records = 0;
    std::uint64_t collisions = 0;  // events (D3)
};

// The trace columns a replay reads: positions, and with leader attributes
// what the safety states need (D24-D26).
ingest::RecordSelection replay_columns(bool has_leader);

// Writes options.output atomically (temporary sibling, renamed when
// complete). Throws davn::Error for a trace that cannot be replayed.
// Warns on stderr naming the UAVs that served no vehicle at any step.
ReplayResult replay(const ReplayOptions& options);

// D3: collision events per step from the collision rows' steps and pairs:
// a (collider, victim) pair logged again on the next step is the same event.
// Step -1 is the step just before the first (a row there counts nowhere but
// continues into step 0); rows of other steps outside [0, steps) are left out.
std::vector<std::int32_t> collision_events_per_step(std::size_t steps, std::span<const std::int32_t> step,
                                                    std::span<const std::int32_t> collider,
                                                    std::span<const std::int32_t> victim);

// davn::Error naming the trace (`name`) unless its steps are uniform and
// scenario.step_s long.
void check_step_length(const formats::TraceReader& trace, std::string_view name, double step_s);

// D3 events of each of the trace's steps, from its collision rows. A row
// logged at the step just before the first recorded one (the end of a
// warm-up) is step -1, so that its event is not counted again at step 0;
// earlier ones are left out.
std::vector<std::int32_t> trace_collision_events(const formats::TraceReader& trace, double step_s);

// The traffic side of a step, the same whatever the UAVs do: the trace
// vehicle of each row and, with leader attributes, its D24-D26 risky and
// blocking durations. Steps must come in order from step 0 (the durations
// carry state). Buffers are reused across steps.
class StepTraffic {
public:
    StepTraffic(const formats::TraceReader& trace, const models::SafetyParams& safety, double step_s);

    void step(std::uint64_t t, const formats::TraceRecords& records, std::size_t first, std::size_t n);

    bool has_leader() const noexcept { return m_has_leader; }
    std::span<const std::uint32_t> vehicle() const noexcept { return m_vehicle; }
    // Empty without leader attributes (the kernel's means are then NaN).
    std::span<const double> risky_time_s() const noexcept;
    std::span<const double> blocking_time_s() const noexcept;

private:
    const std::vector<std::uint8_t>& m_emergency;
    const models::SafetyParams& m_safety;
    double m_step_s;
    bool m_has_leader;
    std::vector<std::uint32_t> m_vehicle;
    std::vector<std::int64_t> m_leader;
    std::vector<std::uint8_t> m_step_emergency;
    std::vector<double> m_risky, m_blocking;
    models::SafetyState m_state;
};

} // namespace davn::pipeline
