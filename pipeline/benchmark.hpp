// SPDX-License-Identifier: MIT
#pragma once

// Placement benchmarks (docs/BENCHMARK.md). A task file fixes the traffic
// (scenario, demand values, duration, traffic seeds by split), the UAVs'
// radio and replay parameters, the metric and the baselines; `make` turns
// it into a sweep (so every engine runs it) and DIR/task.json, the record
// of every trace and baseline dataset; `score` replays a submission (one
// trajectory file per test trace) and ranks it beside the baselines.

#include "pipeline/plan.hpp"
#include "pipeline/score.hpp"
#include "pipeline/statistics.hpp"
#include "pipeline/sweep.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace davn::pipeline {

// The format of task.json; a change that readers must know about is a new name.
inline constexpr std::string_view benchmark_format = "davn-benchmark/1";

struct BenchmarkTask {
    std::filesystem::path file;
    std::string name, description;
    std::int64_t version = 0;
    // [traffic]: the scenario folder (empty: davn's ring) and the sweep's
    // [traffic] keys as TOML text (densities, duration, ...), seeds aside.
    std::filesystem::path scenario;
    std::string scenario_name, scenario_sha256;
    std::string traffic_toml;
    Split split;                     // train, val, test traffic seeds; test required
    std::string replay_toml;         // [replay]: a replay config, the same for every entrant
    std::vector<std::string> baselines;  // trajectory.policy values
    std::string sort = "reward";
    RewardWeights weights;
    // sha256 of the task's content and its scenario's hash.
    std::string sha256;
};

// Reads and checks a task file; davn::Error naming the file and place.
BenchmarkTask load_task(const std::filesystem::path& path);
// A task file, or the name of one of davn's (data/benchmarks/NAME.toml).
std::filesystem::path find_task(const std::string& file_or_name);

// The sweep file that makes a task's traces and baseline datasets in DIR.
std::string task_sweep_text(const BenchmarkTask& task);

struct TaskTrace {
    std::string name;   // d075-s5: the run's label, a submission's file name
    std::string split;
    std::filesystem::path path;  // relative to DIR
    std::uint64_t traffic_seed = 0;
};

// What DIR/task.json records.
struct TaskRecord {
    std::filesystem::path dir;
    std::string task, sha256, davn_version;  // davn_version: the davn that made the baselines
    std::int64_t version = 0, model_version = 0;
    std::string sort;
    RewardWeights weights;
    std::filesystem::path config;  // the replay config, relative to DIR
    std::vector<TaskTrace> traces;
    // Per baseline policy, trace name -> dataset path relative to DIR.
    std::vector<std::pair<std::string, std::map<std::string, std::filesystem::path>>> baselines;

    std::vector<const TaskTrace*> test_traces() const;
};

// DIR/task.json of a task whose sweep `spec` was planned as `plan` (in DIR);
// davn::Error for two traces of one name.
nlohmann::json task_record(const BenchmarkTask& task, const SweepSpec& spec, const SweepPlan& plan);
// Reads DIR/task.json; davn::Error naming the file.
TaskRecord read_task_record(const std::filesystem::path& dir);

// A submission's file for each test trace, in the record's order:
// SUBMISSION/NAME.csv or NAME.h5. davn::Error naming the file for a file
// that is no test trace's, and naming the trace for one without a file.
std::vector<std::filesystem::path> submission_files(const TaskRecord& task, const std::filesystem::path& submission);

// One entry of a leaderboard: its scores over the test traces, each
// metric's mean over the traffic seeds (each seed's mean over its traces)
// with a 95 % interval over the seeds.
struct LeaderRow {
    std::string name;
    bool baseline = false;
    std::size_t traces = 0;
    std::vector<std::uint64_t> traffic_seeds;
    std::vector<MeanInterval> metrics;  // per metrics() entry
};

// `scores` holds one score per test trace, in test_traces() order.
LeaderRow leader_row(const TaskRecord& task, std::string name, bool baseline, std::span<const Score> scores);
nlohmann::json leader_row_json(const LeaderRow& row);

// Scores one entry's datasets or submission files over every test trace.
std::vector<Score> score_baseline(const TaskRecord& task, const std::string& policy);
std::vector<Score> score_submission(const TaskRecord& task, const std::filesystem::path& submission);

// The leaderboard, best first by the task's metric: Markdown for a README
// and JSON for programs; both name the task, its hash and the davn version.
std::string leaderboard_markdown(const TaskRecord& task, const std::vector<LeaderRow>& rows);
// `submission` is null in the JSON of a board of the baselines alone.
std::string leaderboard_json(const TaskRecord& task, const std::optional<LeaderRow>& submission,
                             const std::vector<LeaderRow>& rows);
// Sorts rows best first by the task's metric.
void rank_rows(const TaskRecord& task, std::vector<LeaderRow>& rows);

} // namespace davn::pipeline
