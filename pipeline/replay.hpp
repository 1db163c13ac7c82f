// SPDX-License-Identifier: MIT
#pragma once

// Deterministic replay of a trace against the UAVs (report Algorithm 2):
// every step, the UAV positions from the trajectory models, coverage and
// serving UAV, the per-UAV observation and the step's collisions, written
// as a dataset (formats/dataset.hpp).
//
// The output depends on the trace content, the effective config and the
// seed only (and on the build, recorded as provenance).

#include "ingest/records.hpp"
#include "pipeline/config.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace davn::pipeline {

struct ReplayOptions {
    std::filesystem::path trace;
    std::filesystem::path output;
    std::filesystem::path trajectories;  // a trajectory file (formats/trajectories.hpp); empty: the config's policy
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
ReplayResult replay(const ReplayOptions& options);

// D3: collision events per step from the collision rows' steps and pairs:
// a (collider, victim) pair logged again on the next step is the same event.
// Step -1 is the step just before the first (a row there counts nowhere but
// continues into step 0); rows of other steps outside [0, steps) are left out.
std::vector<std::int32_t> collision_events_per_step(std::size_t steps, std::span<const std::int32_t> step,
                                                    std::span<const std::int32_t> collider,
                                                    std::span<const std::int32_t> victim);

} // namespace davn::pipeline
