// SPDX-License-Identifier: MIT
#pragma once

// `davn score`: what a placement achieved over its trace, from the dataset
// a replay made of it, or from an environment's episode over a whole trace.
// The comparison of many scores (sorting, grouping over traffic seeds, the
// tables) is pipeline/score_table.hpp's.

#include "pipeline/config.hpp"
#include "pipeline/statistics.hpp"
#include "traffic/parameters.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace davn::pipeline {

// D30: reward of a step = sum over UAVs of
//   coverage * (vehicles served / vehicles on the road) - energy * E_i / E_ref
// with E_i the UAV's D18 energy observation and E_ref = P(0) * step_s.
struct RewardWeights {
    double coverage = 1.0;
    double energy = 0.1;  // w_E
};

// One UAV's term of the D30 reward at a step with `vehicles` on the road
// (a step without vehicles has no coverage term).
double reward_term(const RewardWeights& w, std::uint32_t served, std::uint32_t vehicles, double mean_energy_j,
                   double reference_energy_j);

struct Score {
    // Where the score came from, as tables show it: the dataset's path
    // (relative to the sweep's folder for an index's datasets), the trace's
    // file name without .h5 when an index names it, and the index's split.
    std::string dataset;
    std::string trace;
    std::optional<std::string> split;
    std::string trajectory_source;  // "policy report", "file traj.csv sha256 HEX", ...
    std::string trace_content_hash;
    std::optional<traffic::RunInputs> traffic;
    // What made the placement: the run's parameters by index key (density,
    // traffic_seed, ...; scenario when the trace names one), then every key
    // of the effective config ("uav.range_m", "seed" the dataset seed), each
    // as TOML text.
    std::vector<std::pair<std::string, std::string>> parameters;
    std::uint64_t steps = 0;
    std::size_t uavs = 0;
    double duration_s = 0.0;        // steps * step length
    RewardWeights weights;
    // Mean over steps of the D30 reward with `weights`.
    double reward = 0.0;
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

    // The value of a parameter, or nullptr.
    const std::string* parameter(std::string_view key) const;
};

// The metrics a score compares by, in table order: one home for their
// names, units, direction and meaning.
struct Metric {
    std::string_view key;          // the JSON key and --sort's name
    std::string_view heading;      // the table's column
    double table_scale;            // the table shows value * scale
    int decimals;                  // with this many decimals
    std::string_view unit;         // of the JSON value
    bool higher_is_better;
    double Score::*member;
    std::string_view description;
};
std::span<const Metric> metrics();
// Whether `a` ranks before `b` by `metric`: better first, NaN (no value) last.
bool ranks_before(const Metric& metric, double a, double b);
// The metric named `key`; davn::UsageError naming `flag` with the nearest name.
const Metric& find_metric(std::string_view key, std::string_view flag);

// Adds up a score step by step, from a dataset's columns or an environment:
// add_step, then add_uav for each UAV of that step in order.
class ScoreSum {
public:
    ScoreSum(std::size_t uavs, RewardWeights weights, double reference_energy_j);
    void add_step(std::uint32_t vehicles, std::int64_t collisions);
    // One UAV at the step: its served vehicles and observations (mean delay,
    // D18 mean energy, risky and blocking time), its deadline-miss share and
    // the energy it spent (move + D2D + D2V sum).
    void add_uav(std::size_t uav, std::uint32_t served, double mean_delay_s, double miss_share, double risky_s,
                 double blocking_s, double mean_energy_j, double spent_j);
    // The metrics, steps, UAVs and idle UAVs of the sum into `s`.
    void finish(Score& s, double step_s) const;

private:
    struct Weighted {
        double sum = 0.0, weight = 0.0;
        void add(double value, double served);
        double mean() const;
    };
    RewardWeights m_weights;
    double m_reference_energy_j;
    std::uint64_t m_steps = 0;
    std::uint32_t m_step_vehicles = 0;
    double m_vehicles = 0.0, m_served = 0.0, m_mean_energy = 0.0, m_reward = 0.0;
    std::int64_t m_collisions = 0;
    Weighted m_delay, m_miss, m_risky, m_blocking;
    std::vector<double> m_spent;
    std::vector<std::uint64_t> m_served_by;
};

// The UAVs (1-based) whose served vehicles, summed over a replay's steps
// (`served`, one sum per UAV), are 0.
std::vector<std::size_t> idle_uavs(std::span<const std::uint64_t> served);
// "UAV 2 served no vehicle over the whole replay", "UAVs 2, 3 served ...".
std::string idle_uavs_note(std::span<const std::size_t> uavs);

// The parameters of a score (Score::parameters) from the run's inputs and
// the effective config, read (`config`) and as its text (which says which
// keys it holds).
std::vector<std::pair<std::string, std::string>> score_parameters(const std::optional<traffic::RunInputs>& run,
                                                                  const Config& config, std::string_view config_text);

// Reads a dataset (proving its content) and scores it; `dataset` is its path.
Score score_dataset(const std::filesystem::path& path, const RewardWeights& weights = {});

// Scores datasets and sweep folders (each the datasets its index lists, in
// its order, shown by their paths relative to the folder, with their traces'
// file names and splits); `split` keeps one split of the folders' datasets.
// Each dataset is read in a child process (damaged HDF5 can crash the
// library). A sweep's index.json stands for its folder. davn::UsageError
// for a split a folder lacks or with a dataset file; davn::Error for an
// index that lists no dataset.
std::vector<Score> score_inputs(const std::vector<std::string>& inputs, const std::string& split,
                                const RewardWeights& weights);

// JSON pieces every score output shares: a number, null where it is not
// finite; the reward's weights {"coverage", "energy"}; and per metric of
// metrics() its mean and 95 % interval, {"mean", "low", "high"}, into `row`.
nlohmann::json number_or_null(double v);
nlohmann::json reward_weights_json(const RewardWeights& w);
void add_metric_intervals(nlohmann::json& row, std::span<const MeanInterval> per_metric);

// One score as JSON (SI units; non-finite values as null; parameters with
// typed values), and back (null as NaN; davn::Error naming `file`, the
// dataset scored, for a row that lacks a field).
nlohmann::json score_row(const Score& score);
Score score_from_row(const nlohmann::json& row, const std::filesystem::path& file);

} // namespace davn::pipeline
