// SPDX-License-Identifier: MIT
#pragma once

// The keys of a score row (score_row: `davn score --json`, each dataset's
// "score" in a release's data/release.json), each with its kind, unit and
// meaning. The metrics' rows come from pipeline::metrics(), their one
// home; the others are below. A release's croissant.json describes its
// scores by this table; tests/pipeline/score_fields.cpp fails while it and
// score_row differ.

#include <string_view>
#include <vector>

namespace davn::pipeline {

enum class ScoreKind {
    text,
    integer,
    number,      // null where it is not finite (NaN: nothing to average)
    integers,    // a list
    parameters,  // the run's traffic parameters by JSON key (traffic::for_each_parameter), null without a run
    object,      // named values: every parameter of the placement, the reward's weights
};

struct ScoreField {
    std::string_view key;
    ScoreKind kind;
    std::string_view unit;  // "1" for a share or count, empty for text
    std::string_view meaning;
};

// Every key in score_row's order, the metrics' among them.
std::vector<ScoreField> score_fields();

} // namespace davn::pipeline
