// SPDX-License-Identifier: MIT
#pragma once

// Trajectory files: the UAVs' positions at every step of a trace, for
// `davn replay --trajectories` and from `davn trajectories` (D28).
//
// CSV, long format, a header naming the columns time, uav, x, y, z (others,
// such as the unnamed index pandas writes, are ignored): one row per UAV
// and step, UAVs numbered 1..U as in a dataset's /uav, positions in m in
// the ring's frame, times in s. Or HDF5: /time [T] and /position [T, U, 3]
// (x, y, z). Chosen by the file's extension (.csv, .h5).

#include "models/placement.hpp"

#include <filesystem>
#include <span>
#include <string>

namespace davn::formats {

struct TrajectoryFile {
    models::Positions positions;  // one row per step of the trace
    std::string name;             // file name, without folder
    std::string sha256;           // of the file's bytes
};

// Reads a trajectory file against the trace's step times: every step must
// have a position of every UAV (1 <= U <= 64), at a time within half a
// step of it; values finite, z > 0. Anything else is davn::Error naming
// the file and line (or the dataset and element of an HDF5 file).
TrajectoryFile read_trajectories(const std::filesystem::path& path, std::span<const double> step_times, double step_s);

// Writes positions at the given step times (CSV or HDF5 by extension),
// under a temporary name renamed when complete. Numbers in shortest
// round-trip form, so that reading the file back gives the same doubles.
void write_trajectories(const std::filesystem::path& path, std::span<const double> step_times,
                        const models::Positions& positions, bool force);

} // namespace davn::formats
