// SPDX-License-Identifier: MIT
#pragma once

// `davn score`: what a placement achieved over its trace, from the dataset
// a replay made of it. Datasets of one trace side by side rank placements.

#include "traffic/parameters.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace davn::pipeline {

struct Score {
    std::string dataset;            // file name
    std::string trajectory_source;  // "policy report", "file traj.csv SHA256", ...
    std::string trace_content_hash;
    std::optional<traffic::RunInputs> traffic;
    std::uint64_t steps = 0;
    std::size_t uavs = 0;
    double duration_s = 0.0;        // steps * step length
    // Over all vehicle-steps: the share served by some UAV (D8).
    double coverage = 0.0;
    // Over the served vehicle-steps: the mean request delay (D23), the share
    // of requests over the deadline (D23), the mean risky and blocking times
    // (D26; NaN without leader attributes).
    double mean_delay_s = 0.0;
    double deadline_miss_share = 0.0;
    double mean_risky_time_s = 0.0;
    double mean_blocking_time_s = 0.0;
    // Per UAV, mean over the UAVs: the energy spent (move + D2D + D2V over
    // its served vehicles, D14-D17) per hour of trace, and the observation
    // mean_energy (D18) per step.
    double energy_j_per_hour = 0.0;
    double mean_energy_j = 0.0;
    std::int64_t collisions = 0;    // events (D3)
    // The UAVs (1..U, as /uav) that served no vehicle at any step: from the
    // observations' `vehicles`, which hold every UAV's served count.
    std::vector<std::size_t> idle_uavs;
};

// The UAVs (1-based) whose served vehicles, summed over a replay's steps
// (`served`, one sum per UAV), are 0.
std::vector<std::size_t> idle_uavs(std::span<const std::uint64_t> served);
// "UAV 2 served no vehicle over the whole replay", "UAVs 2, 3 served ...".
std::string idle_uavs_note(std::span<const std::size_t> uavs);

// Reads a dataset (proving its content) and scores it.
Score score_dataset(const std::filesystem::path& path);

// An aligned table for people (delay in microseconds, energy in kJ per
// hour; below it a note for each dataset with idle UAVs), and JSON for
// programs (SI units; non-finite values as null; idle_uavs a list).
std::string score_table(std::span<const Score> scores);
std::string score_json(std::span<const Score> scores);
// One row of score_json, and back (null as NaN; davn::Error naming `file`,
// the dataset scored, for a row that lacks a field).
nlohmann::json score_row(const Score& score);
Score score_from_row(const nlohmann::json& row, const std::filesystem::path& file);

} // namespace davn::pipeline
