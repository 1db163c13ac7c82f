// SPDX-License-Identifier: MIT
#pragma once

// Scores side by side: sorted best first by one metric, the parameters that
// differ between them shown, and grouped over traffic seeds with a mean and
// a 95 % interval (pipeline/statistics.hpp); as a table for people, CSV and
// JSON for programs.

#include "pipeline/score.hpp"
#include "pipeline/statistics.hpp"

#include <span>
#include <string>
#include <vector>

namespace davn::pipeline {

// Sorts best first by `metric` (NaN last); rows that tie keep their order.
void sort_scores(std::vector<Score>& scores, const Metric& metric);

// The parameter keys whose values differ between the scores, in their
// order (traffic first, then the config's keys).
std::vector<std::string> varying_parameters(std::span<const Score> scores);

// Scores of one setting over traffic seeds: every parameter but the seed
// (and the trajectory file, one per trace) equal.
struct ScoreGroup {
    std::vector<std::pair<std::string, std::string>> parameters;  // the setting
    std::vector<std::uint64_t> traffic_seeds;                     // of its rows, in order
    std::vector<std::size_t> rows;                                // indices into the scores
    std::vector<MeanInterval> metrics;                            // per metrics() entry
};

// Groups scores by the parameters named in `by` (keys, or their last part:
// "policy" for trajectory.policy) and every other parameter that varies
// but the traffic seed, ordered as the first row of each. davn::UsageError
// for a name that is no parameter, or a group of fewer than 2 traffic seeds
// or with a seed twice; davn::Error for a score without traffic.
std::vector<ScoreGroup> group_scores(std::span<const Score> scores, std::span<const std::string> by);
// Sorts groups best first by the mean of `metric`.
void sort_groups(std::vector<ScoreGroup>& groups, const Metric& metric);

// The line above a table: the reward's weights and the order.
std::string score_heading(std::span<const Score> scores, const Metric& sort);

std::string score_table(std::span<const Score> scores);
std::string score_csv(std::span<const Score> scores);
std::string score_json(std::span<const Score> scores, const Metric& sort);

std::string group_table(std::span<const Score> scores, std::span<const ScoreGroup> groups,
                        std::span<const std::string> by);
std::string group_csv(std::span<const Score> scores, std::span<const ScoreGroup> groups,
                      std::span<const std::string> by);
std::string group_json(std::span<const Score> scores, std::span<const ScoreGroup> groups, const Metric& sort);

// A (key, TOML text) value for people: strings without their quotes.
std::string parameter_display(const std::string& toml_text);

} // namespace davn::pipeline
