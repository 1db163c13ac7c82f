// SPDX-License-Identifier: MIT
#pragma once

// Sweeps: a grid over traffic (density, seed, duration, warm-up, vehicle
// mix) and over replay config keys, as an explicit list of independent jobs
// (traffic -> ingest -> replay). Each job is one davn command over plain
// files, content-addressed by its inputs: its output path holds its key, so
// an existing output is up to date and is reused, and an engine (here a
// local process pool; Snakemake or Slurm through jobs.json) runs the plan.

#include "pipeline/plan.hpp"
#include "traffic/parameters.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace davn::pipeline {

struct SweepSpec {
    std::string name;
    std::filesystem::path source;      // the sweep file
    // Relative paths in the sweep file resolve against its folder; the
    // defaults are out/NAME and, for the store, the output folder itself.
    std::filesystem::path output_dir;  // jobs.json, index.json, sweep/, logs/
    std::filesystem::path store_dir;   // runs/, traces/, configs/, datasets/; empty: output_dir

    // [traffic]: the scenario folder (traffic.scenario; empty: davn's ring)
    // and a value or a list of values for each traffic parameter of its
    // demand kind (traffic/parameters.hpp); every combination is one SUMO
    // run, the table's first parameter varying slowest.
    std::filesystem::path scenario;
    std::string scenario_replay;  // its replay defaults (scenario.toml's [replay]), which the replays layer under theirs
    std::filesystem::path scenario_file;  // its scenario.toml, for messages
    std::string scenario_sha256;          // its hash, which the traffic keys take
    std::vector<traffic::Parameters> runs;
    std::map<std::string, std::string> traffic_places;  // sweep key -> "file:line:column" of its value

    // [replay]: the base config and the grid of keys given lists of values
    // (each value kept as TOML text, e.g. "500.0" or "[0.0, 90.0, 0.0, 90.0]").
    // A replay's config holds the keys these set (pipeline::set_keys_text);
    // the trace's scenario and road give the rest when it runs.
    std::filesystem::path base_config;  // empty: the built-in defaults
    struct Axis {
        std::string key;
        std::vector<std::string> values;
        std::string where;  // "sweep.toml:12:1", for messages
    };
    std::vector<Axis> grid;
    std::vector<std::uint64_t> dataset_seeds;  // empty: the config's seed
    bool per_vehicle = false;

    // [split]: which traffic seeds are for training, validation and testing.
    Split split;
};

// Reads a sweep file; errors (davn::UsageError) name the key and place.
SweepSpec load_sweep(const std::filesystem::path& path);

// The jobs of a sweep. `sumo_version` and `scenario_sha256` enter the
// traffic keys, so another SUMO or an edited scenario makes new runs.
SweepPlan plan_sweep(const SweepSpec& spec, const std::string& sumo_version, const std::string& scenario_sha256);

// Writes what engines need and runs nothing: the folders, every replay's
// config in the store, copies of the sweep file and its base config under
// sweep/, and jobs.json. Refuses (UsageError) an output folder that holds
// another sweep's plan: each sweep keeps its own index.
void write_plan(const SweepSpec& spec, const SweepPlan& plan, const std::filesystem::path& davn_binary);

struct SweepSummary {
    std::size_t ran = 0, reused = 0, failed = 0, skipped = 0;
    std::vector<std::filesystem::path> datasets;  // every dataset of the sweep, in plan order
};

// "2 jobs failed, 6 skipped (they need a failed one)": each job once, as the summary counts it.
std::string failures_text(const SweepSummary& s);

// Writes the plan, then runs the missing jobs with up to `parallel`
// processes of `davn_binary` in the output folder, then writes index.json.
// A failed job's log stays under logs/; its dependants are skipped.
SweepSummary run_sweep(const SweepSpec& spec, const SweepPlan& plan, const std::filesystem::path& davn_binary,
                       unsigned parallel, bool progress);

// What OUTPUT_DIR/index.json lists of one dataset: its path and its
// trace's, relative to OUTPUT_DIR as the index holds them, and its split.
struct IndexedDataset {
    std::filesystem::path dataset, trace;
    std::optional<std::string> split;
};
struct SweepIndex {
    std::string sweep;
    Split split;  // empty: the sweep declares none
    std::vector<IndexedDataset> datasets;  // in plan order (traffic first, then the grid)
};
// Reads a finished sweep's index; errors name the index and place.
SweepIndex read_sweep_index(const std::filesystem::path& output_dir);

} // namespace davn::pipeline
