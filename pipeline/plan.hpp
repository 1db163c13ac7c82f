// SPDX-License-Identifier: MIT
#pragma once

// A sweep's plan: every job as one davn command over plain files, and the
// plan's file (jobs.json, docs/JOBS.md) that other engines run. Paths in a
// plan are relative to the sweep's output folder, where jobs.json lies and
// where every command runs; the store (runs/, traces/, configs/, datasets/)
// may be that folder or a folder shared by several sweeps.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace davn::pipeline {

// The format of jobs.json; a change that readers must know about is a new name.
inline constexpr std::string_view plan_format = "davn-jobs/1";

// A sweep's [split]: traffic seeds by use, in the order train, val, test
// (only the names given). A split says how datasets are used, not what they
// hold, so it enters no key.
using Split = std::vector<std::pair<std::string, std::vector<std::uint64_t>>>;

// The split that lists `traffic_seed`, or nullopt when none does.
std::optional<std::string> split_of(const Split& split, std::uint64_t traffic_seed);

struct SweepJob {
    std::string kind;                   // "traffic", "ingest" or "replay"
    std::string key;                    // sha256 of the job's inputs
    std::vector<std::string> args;      // davn arguments (without the program name)
    std::filesystem::path output;       // what the job makes; present = done
    std::vector<std::filesystem::path> inputs;  // what it reads from the store
    std::vector<std::size_t> depends;   // indices of jobs that must finish first
    std::string group;                  // the (density, seed) chain: its run's short key
    std::string label;                  // short human description
    // For the index: traffic parameters, and the grid values of a replay.
    std::vector<std::pair<std::string, std::string>> parameters;

    std::filesystem::path log() const;  // logs/KIND-SHORTKEY.log
    // What proves the job done: its output, or for a run folder (which an
    // engine may make empty before the job) the manifest in it.
    std::filesystem::path done_marker() const;
};

// The store's folders, one per kind of output.
inline constexpr const char* store_folders[] = {"runs", "traces", "configs", "datasets"};

struct SweepPlan {
    std::string name;
    std::filesystem::path store;        // relative to the output folder; "." by default
    std::string sumo_version;           // what the traffic keys were planned for
    std::string scenario_sha256;
    // The scenario's copy under sweep/scenarios/, relative, that traffic jobs run;
    // empty: davn's ring, from its data folder.
    std::filesystem::path scenario;
    std::filesystem::path sweep_file;   // the copies under sweep/, relative
    std::filesystem::path base_config;  // empty: the built-in defaults
    Split split;                        // empty: the sweep declares none
    std::vector<SweepJob> jobs;         // in dependency order
    // The replays' effective configs, (path, text), each once: named by
    // their content, shared by every chain that replays with them.
    std::vector<std::pair<std::filesystem::path, std::string>> configs;
};

// Parameters as (key, TOML text of the value) pairs, as JSON with typed
// values: "400.0" a number, "\"hover\"" a string; text that is no TOML
// value stays a string.
nlohmann::json parameter_json(const std::string& text);
nlohmann::json parameters_json(const std::vector<std::pair<std::string, std::string>>& parameters);
// The inverse of parameter_json: a typed JSON value as TOML text.
std::string parameter_text(const nlohmann::json& value);

// Writes jobs.json of a plan, deterministic; `davn` is the program engines run.
void write_plan_json(std::ostream& to, const SweepPlan& plan, const std::filesystem::path& davn);

// Reads OUTPUT_DIR/jobs.json back; errors name the file and the entry.
SweepPlan read_plan(const std::filesystem::path& jobs_json);

// The sweep whose plan or index OUTPUT_DIR holds (its jobs.json, else its
// index.json, of any davn version); nullopt for a folder of none.
std::optional<std::string> sweep_in(const std::filesystem::path& output_dir);

// Refuses (UsageError) to write sweep `name`'s plan or index into a folder
// that holds another sweep's: each sweep keeps its own index.
void check_sweep_folder(const std::filesystem::path& output_dir, const std::string& name);

// What a job is, seen from the files: its output present, a live temporary
// of it, a log without output (it failed, or a killed run left it), or none.
enum class Found { done, running, failed, missing };

struct PlanStatus {
    std::vector<Found> jobs;  // per job of the plan
    std::size_t done = 0, running = 0, failed = 0, missing = 0;
    std::vector<std::string> removed;  // stale temporaries removed, as messages
};

// Looks at the outputs of every job; first removes the temporaries of jobs
// that are gone (common/files: stale_temporaries).
PlanStatus plan_status(const std::filesystem::path& output_dir, const SweepPlan& plan);

// Writes OUTPUT_DIR/index.json over the datasets present; returns the
// datasets listed, in plan order.
std::vector<std::filesystem::path> write_index(const std::filesystem::path& output_dir, const SweepPlan& plan,
                                               const PlanStatus& status);

} // namespace davn::pipeline
