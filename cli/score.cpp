// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "pipeline/isolated.hpp"
#include "pipeline/score.hpp"
#include "pipeline/sweep.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace davn::cli {

namespace {

struct ScoreArgs {
    std::vector<std::string> datasets;
    bool json = false;
};

} // namespace

void add_score(CLI::App& app) {
    auto a = std::make_shared<ScoreArgs>();
    auto* sub = app.add_subcommand("score", "score placements: what each dataset's UAVs achieved over its trace");
    sub->add_option("DATASET", a->datasets,
                    "datasets made by 'davn replay' (.h5), or a sweep's output folder (its index.json's datasets)")
        ->required();
    sub->add_flag("--json", a->json, "JSON for programs instead of the table");
    sub->footer("One row per dataset: coverage (served / vehicles over all steps), mean request delay and\n"
                "deadline-miss share over served vehicles, energy per UAV per hour, mean risky and blocking\n"
                "time of served vehicles, collision events; below the table, a note for each dataset whose\n"
                "UAVs served no vehicle at any step. Datasets of one trace side by side rank placements\n"
                "(docs/PLACEMENT.md).");
    sub->callback([a] {
        std::vector<std::filesystem::path> datasets;
        for (const auto& d : a->datasets) {
            if (std::filesystem::is_directory(d)) {
                for (const auto& p : pipeline::sweep_datasets(d)) datasets.push_back(p);
            } else {
                datasets.emplace_back(d);
            }
        }
        std::vector<pipeline::Score> scores;
        for (const auto& d : datasets) {
            // Each dataset is read in a child process (damaged HDF5 can crash the library).
            const auto row = pipeline::read_isolated_json(d, [&] { return pipeline::score_row(pipeline::score_dataset(d)); });
            scores.push_back(pipeline::score_from_row(row, d));
        }
        fmt::print("{}", a->json ? pipeline::score_json(scores) : pipeline::score_table(scores));
    });
}

} // namespace davn::cli
