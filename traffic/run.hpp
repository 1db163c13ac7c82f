// SPDX-License-Identifier: MIT
#pragma once

// One SUMO run of the ring scenario for one (density, seed), recorded in a
// run folder with its manifest (docs/TRAFFIC.md).

#include "traffic/routes.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace davn::ingest {
class ByteQueue;
}

namespace davn::traffic {

// What a run simulates; the defaults are the report's mix (D2).
struct Parameters {
    double density_veh_per_km = 0.0;
    std::uint64_t seed = 0;
    std::int64_t duration_ms = 3'600'000;
    std::int64_t warmup_ms = 0;
    double aggressive_share = 0.15;
    double emergency_share = 0.03;
};

// Everything a run's recording depends on: two runs with equal inputs give
// the same FCD (SUMO is deterministic for a seed), apart from SUMO's
// "generated on" comment.
struct RunInputs {
    Parameters parameters;
    std::string sumo_version;     // "Eclipse SUMO sumo Version 1.15.0"
    std::string scenario_sha256;  // scenario_hash() of the scenario folder
};

// The content address of a run: sha256 of its inputs (docs/TRAFFIC.md),
// recorded as the manifest's "job".
std::string job_key(const RunInputs& inputs);

// A parameter outside what a run accepts: which one, its value as given,
// the rule it breaks, and for a rule over two parameters the other one.
struct Problem {
    std::string_view field;  // "density", "seed", "duration", "warmup", "aggressive", "emergency"
    std::string value;
    std::string rule;
    std::string_view other_field = {};
    std::string other_value = {};
};
std::optional<Problem> check(const Parameters& p);

// check() as davn traffic's flags say it: UsageError "invalid --duration
// 3600.1 s: must be a positive multiple of the 0.4 s step".
void validate(const Parameters& p);

struct RunOptions {
    Parameters parameters;
    std::filesystem::path run_dir;
    std::filesystem::path scenario_dir;     // empty: default_scenario_dir()
    // A planned job's SUMO and scenario: a run on a machine with others
    // fails (davn::Error) before it starts. Empty: not checked.
    std::string expect_sumo_version;
    std::string expect_scenario_sha256;
    bool force = false;                     // replace an existing run_dir
    std::vector<std::string> command_line;  // recorded in the manifest as given
    bool show_progress = true;
    // Also receives every byte of the FCD as SUMO writes it (a trace made
    // during the run); closed with fcd.xml.gz's facts, or aborted.
    std::shared_ptr<ingest::ByteQueue> fcd_tap;
};

struct RunResult {
    bool ok = false;
    std::filesystem::path run_dir;      // RUN_DIR, or RUN_DIR.failed
    std::string failure;                // why the run failed (empty when ok)
    std::vector<std::string> log_tail;  // SUMO's last log lines, on failure
    VehicleCounts counts;
    std::uint64_t collisions = 0;       // <collision> records in collisions.xml
    double wall_time_s = 0.0;
    std::chrono::steady_clock::time_point sumo_ended;  // when SUMO was reaped
};

// Runs SUMO in a temporary sibling folder and renames it to run_dir when
// SUMO exited 0 and the FCD is complete (closed, last timestep = last step
// of the duration, every timestep holding every vehicle, every position on
// the ring); otherwise keeps it as RUN_DIR.failed with status "failed".
// SUMO writes the FCD into a FIFO; davn compresses it into fcd.xml.gz and
// checks it as it passes (traffic/fcd_stream.hpp).
// Throws davn::UsageError for bad options or an existing run_dir without
// force, davn::Error when SUMO or netconvert cannot be found.
RunResult run_traffic(const RunOptions& options);

} // namespace davn::traffic
