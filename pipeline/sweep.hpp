// SPDX-License-Identifier: MIT
#pragma once

// Sweeps: a grid over traffic (density, seed, duration, warm-up, vehicle
// mix) and over replay config keys, as an explicit list of independent jobs
// (traffic -> ingest -> replay). Each job is one davn command over plain
// files, content-addressed by its inputs: its output path holds its key, so
// an existing output is up to date and is reused, and a scheduler (here a
// local process pool; later a cluster's) can run the list as it is.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace davn::pipeline {

struct SweepSpec {
    std::string name;
    std::filesystem::path source;      // the sweep file
    std::filesystem::path output_dir;  // where runs/, traces/, configs/, datasets/ go

    // [traffic]: every combination is one SUMO run.
    std::vector<double> densities;
    std::vector<std::uint64_t> seeds;
    std::vector<std::int64_t> durations_ms;
    std::vector<std::int64_t> warmups_ms;
    std::vector<double> aggressive_shares;
    std::vector<double> emergency_shares;
    std::map<std::string, std::string> traffic_places;  // key -> "file:line:column" of its value

    // [replay]: the base config and the grid of keys given lists of values
    // (each value kept as TOML text, e.g. "500.0" or "[0.0, 90.0, 0.0, 90.0]").
    std::filesystem::path base_config;  // empty: the built-in defaults
    struct Axis {
        std::string key;
        std::vector<std::string> values;
        std::string where;  // "sweep.toml:12:1", for messages
    };
    std::vector<Axis> grid;
    std::vector<std::uint64_t> dataset_seeds;  // empty: the config's seed
    bool per_vehicle = false;
};

// Reads a sweep file; errors (davn::UsageError) name the key and place.
SweepSpec load_sweep(const std::filesystem::path& path);

struct SweepJob {
    std::string kind;                  // "traffic", "ingest" or "replay"
    std::string key;                   // sha256 of the job's inputs
    std::vector<std::string> args;     // davn arguments (without the program name)
    std::filesystem::path output;      // what the job makes; present = done
    std::vector<std::size_t> depends;  // indices of jobs that must finish first
    // Plain files the job reads that the sweep itself writes (a replay's
    // effective config), as (path, content).
    std::vector<std::pair<std::filesystem::path, std::string>> inputs;
    std::string label;                 // short human description
    // For the index: traffic parameters, and the grid values of a replay.
    std::vector<std::pair<std::string, std::string>> parameters;
};

struct SweepPlan {
    std::vector<SweepJob> jobs;  // in dependency order
};

// The jobs of a sweep. `sumo_version` and `scenario_sha256` enter the
// traffic keys, so another SUMO or an edited scenario makes new runs.
SweepPlan plan_sweep(const SweepSpec& spec, const std::string& sumo_version, const std::string& scenario_sha256);

struct SweepSummary {
    std::size_t ran = 0, reused = 0, failed = 0, skipped = 0;
    std::vector<std::filesystem::path> datasets;  // every dataset of the sweep, in plan order
};

// Runs the missing jobs with up to `parallel` processes of `davn_binary`,
// writes the job list (jobs.json) before and the index (index.json) after.
// A failed job's log stays under logs/; its dependants are skipped.
SweepSummary run_sweep(const SweepSpec& spec, const SweepPlan& plan, const std::filesystem::path& davn_binary,
                       unsigned parallel, bool progress);

// The datasets a finished sweep lists in OUTPUT_DIR/index.json, in plan
// order (traffic first, then the grid); errors name the index and place.
std::vector<std::filesystem::path> sweep_datasets(const std::filesystem::path& output_dir);

// Writes the job list as JSON (kind, key, command, output, depends) for
// other schedulers; deterministic.
std::string jobs_json(const SweepPlan& plan);

} // namespace davn::pipeline
