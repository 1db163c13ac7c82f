// SPDX-License-Identifier: MIT
#pragma once

#include "pipeline/routes.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

// The traffic stage: one SUMO run of the ring scenario for one (density,
// seed), recorded in a run folder with its manifest (docs/TRAFFIC.md).
namespace davn::pipeline {

inline constexpr std::int64_t traffic_step_ms = 400;  // the report's sampling period (D2)

struct TrafficOptions {
    double density_veh_per_km = 0.0;
    std::uint64_t seed = 0;
    std::int64_t duration_ms = 3'600'000;
    std::int64_t warmup_ms = 0;
    double aggressive_share = 0.15;
    double emergency_share = 0.03;
    bool force = false;
    std::filesystem::path run_dir;
    std::filesystem::path scenario_dir;     // empty: the source tree's data/scenarios/ring
    std::vector<std::string> command_line;  // recorded in the manifest as given
    bool show_progress = true;
};

struct TrafficResult {
    bool ok = false;
    std::filesystem::path run_dir;         // RUN_DIR, or RUN_DIR.failed
    std::string failure;                   // why the run failed (empty when ok)
    std::vector<std::string> log_tail;     // SUMO's last log lines, on failure
    VehicleCounts counts;
    std::uint64_t collisions = 0;          // <collision> records in collisions.xml
    double wall_time_s = 0.0;
};

// Checks the options (davn::UsageError naming the argument).
void validate(const TrafficOptions& options);

// Runs the stage: writes the run in a temporary sibling folder and renames
// it to options.run_dir when SUMO exited 0 and the FCD is complete (closed,
// last timestep = last step of the duration, every timestep holding every
// vehicle); otherwise keeps it as RUN_DIR.failed with status "failed".
// Throws davn::UsageError for bad options or an existing RUN_DIR without
// force, davn::Error when SUMO or netconvert cannot be found.
TrafficResult run_traffic(const TrafficOptions& options);

// The first line of `sumo --version` for the sumo that run_traffic would
// use (DAVN_SUMO or sumo on PATH): the version that enters job keys.
// Throws davn::Error, saying how to install SUMO, when there is none.
std::string sumo_version();

// The scenario folder of the source tree (data/scenarios/ring).
std::filesystem::path default_scenario_dir();

// sha256 over the scenario's input files (name and content, in name order)
// and the netconvert options: two runs with equal hashes drive SUMO from
// the same road and vehicle types.
std::string scenario_hash(const std::filesystem::path& scenario_dir);

// The content address of one traffic job: sha256 of its inputs (SUMO
// version, scenario hash, density, seed, duration, warmup, shares, step),
// as recorded in the manifest's "job" field.
std::string traffic_job_key(const TrafficOptions& options, std::string_view sumo_version,
                            std::string_view scenario_sha256);

// Reads RUN_DIR/manifest.json and refuses (davn::Error) a run folder whose
// manifest is missing, unreadable or does not say status "ok".
nlohmann::json load_run_manifest(const std::filesystem::path& run_dir);

// "3600", "60.4", "0.4" -> milliseconds exactly; davn::UsageError naming
// `argument` for anything else (negative, not a decimal, finer than 1 ms).
std::int64_t parse_seconds_ms(std::string_view text, std::string_view argument);

} // namespace davn::pipeline
