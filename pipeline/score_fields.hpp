// SPDX-License-Identifier: MIT
#pragma once

// The keys of a score row (score_row: `davn score --json`, each dataset's
// "score" in a release's data/release.json), each with its kind, unit and
// meaning. This is the one table of them: a release's croissant.json
// describes its scores by it. A key added to score_row is a row here;
// tests/pipeline/score_fields.cpp fails while the two differ.

#include <string_view>

namespace davn::pipeline {

enum class ScoreKind {
    text,
    integer,
    number,      // null where it is not finite (NaN: nothing to average)
    integers,    // a list
    parameters,  // the run's traffic parameters by JSON key (traffic::for_each_parameter), null without a run
};

struct ScoreField {
    std::string_view key;
    ScoreKind kind;
    std::string_view unit;  // "1" for a share or count, empty for text
    std::string_view meaning;
};

// In the order croissant.json lists them.
// clang-format off
inline constexpr ScoreField score_fields[] = {
    {"dataset", ScoreKind::text, "", "the dataset's file name (in a release, its name in data/datasets/)"},
    {"trajectory_source", ScoreKind::text, "",
     "where the UAVs' positions came from: 'policy NAME', or 'file NAME SHA256' for a trajectory file"},
    {"trace_content_hash", ScoreKind::text, "", "content hash of the trace the dataset was replayed from"},
    {"traffic", ScoreKind::parameters, "", "the traffic parameters of the SUMO run that made the trace"},
    {"steps", ScoreKind::integer, "1", "steps replayed"},
    {"uavs", ScoreKind::integer, "1", "UAVs placed"},
    {"duration_s", ScoreKind::number, "s", "time replayed: steps times the step length"},
    {"coverage", ScoreKind::number, "1", "share of the vehicle-steps served by some UAV (D8)"},
    {"mean_delay_s", ScoreKind::number, "s", "mean request delay over the served vehicle-steps (D23)"},
    {"deadline_miss_share", ScoreKind::number, "1",
     "share of requests over the deadline, over the served vehicle-steps (D23)"},
    {"mean_risky_time_s", ScoreKind::number, "s",
     "mean risky time over the served vehicle-steps (D24, D26; null without leader attributes)"},
    {"mean_blocking_time_s", ScoreKind::number, "s",
     "mean blocking time over the served vehicle-steps (D25, D26; null without leader attributes)"},
    {"energy_j_per_hour_per_uav", ScoreKind::number, "J/h",
     "energy a UAV spends (move, D2D and D2V over its served vehicles, D14-D17) per hour of trace, mean over the UAVs"},
    {"mean_energy_j_per_step", ScoreKind::number, "J",
     "the observation mean_energy (D18), mean over the UAVs and steps"},
    {"collisions", ScoreKind::integer, "1", "collision events in the trace (D3)"},
    {"idle_uavs", ScoreKind::integers, "1", "the UAVs (1..U, as /uav) that served no vehicle at any step"},
};
// clang-format on

} // namespace davn::pipeline
