// SPDX-License-Identifier: MIT
#pragma once

// `davn trajectories`: the positions a policy (D29) gives the UAVs over a
// trace, written as a trajectory file that `davn replay --trajectories`
// takes back.

#include "pipeline/config.hpp"

#include <cstdint>
#include <filesystem>

namespace davn::pipeline {

struct TrajectoryExport {
    std::filesystem::path trace;
    std::filesystem::path output;  // .csv or .h5
    Config config;                 // its trajectory.policy and seed
    bool force = false;
};

struct TrajectoryExportResult {
    std::size_t uavs = 0;
    models::Policy policy = models::Policy::report;  // the policy flown, over the trace's scenario (D31)
};

// The trace is read in a child process (formats::read_isolated); the
// output is written under a temporary name. The config is layered over the
// trace's scenario as a replay's (pipeline/scenario.hpp).
TrajectoryExportResult export_trajectories(const TrajectoryExport& options);

} // namespace davn::pipeline
