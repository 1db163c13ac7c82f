// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/text.hpp"
#include "pipeline/score_table.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace davn::cli {

namespace {

namespace fs = std::filesystem;

struct ScoreArgs {
    std::vector<std::string> datasets;
    bool json = false, csv = false;
    std::string sort = "reward";
    std::vector<std::string> by;
    std::string split;
    pipeline::RewardWeights weights;
};

} // namespace

void add_score(CLI::App& app) {
    auto a = std::make_shared<ScoreArgs>();
    auto* sub = app.add_subcommand("score", "score placements: what each dataset's UAVs achieved over its trace");
    sub->add_option("DATASET", a->datasets,
                    "datasets made by 'davn replay' (.h5), or a sweep's output folder (its index.json's datasets)")
        ->required();
    auto* json = sub->add_flag("--json", a->json, "JSON for programs instead of the table");
    sub->add_flag("--csv", a->csv, "CSV for programs: one row per dataset (or group), every parameter a column")
        ->excludes(json);
    sub->add_option("--sort", a->sort, "metric to sort by, best first (default reward; coverage, mean_delay_s, ...)");
    sub->add_option("--by", a->by,
                    "group over traffic seeds by these parameters (e.g. density,policy): mean and 95 % interval")
        ->delimiter(',');
    sub->add_option("--split", a->split, "only the datasets of this split of a sweep (train, val, test)");
    sub->add_option("--coverage-weight", a->weights.coverage, "the reward's weight of coverage (D30; default 1)");
    sub->add_option("--energy-weight", a->weights.energy, "the reward's weight of energy (D30, w_E; default 0.1)");
    sub->footer("One row per dataset, sorted best first: the parameters that differ between the rows, then the\n"
                "reward (D30), coverage (served / vehicles over all steps), mean request delay and deadline-miss\n"
                "share over served vehicles, energy per UAV per hour, mean risky and blocking time of served\n"
                "vehicles, collision events, and the trace (its file name in a sweep); below the table, a note for\n"
                "each dataset whose UAVs served no vehicle at any step. --by groups the rows over traffic seeds\n"
                "(Student's t interval; every group needs 2 seeds or more). docs/PLACEMENT.md.");
    sub->callback([a] {
        const auto& sort = pipeline::find_metric(a->sort, "--sort");
        auto scores = pipeline::score_inputs(a->datasets, a->split, a->weights);
        if (!a->by.empty()) {
            auto groups = pipeline::group_scores(scores, a->by);
            pipeline::sort_groups(groups, sort);
            if (a->json) fmt::print("{}", pipeline::group_json(scores, groups, sort));
            else if (a->csv) fmt::print("{}", pipeline::group_csv(scores, groups, a->by));
            else fmt::print("{}{}", pipeline::score_heading(scores, sort), pipeline::group_table(scores, groups, a->by));
            return;
        }
        pipeline::sort_scores(scores, sort);
        if (a->json) fmt::print("{}", pipeline::score_json(scores, sort));
        else if (a->csv) fmt::print("{}", pipeline::score_csv(scores));
        else fmt::print("{}{}", pipeline::score_heading(scores, sort), pipeline::score_table(scores));
    });
}

} // namespace davn::cli
