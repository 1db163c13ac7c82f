// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "pipeline/sweep.hpp"
#include "traffic/scenario.hpp"
#include "traffic/sumo.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <thread>

namespace davn::cli {

namespace {

struct SweepArgs {
    std::string file;
    unsigned jobs = 1;
    std::string output;
    bool list = false;
    bool quiet = false;
};

} // namespace

void add_sweep(CLI::App& app) {
    auto a = std::make_shared<SweepArgs>();
    auto* sub = app.add_subcommand("sweep", "run a grid of traffic runs and replays, reusing every stored result");
    sub->add_option("SWEEP", a->file, "sweep file (TOML), e.g. data/configs/default-sweep.toml")->required();
    sub->add_option("-j,--jobs", a->jobs, "jobs to run at once (default 1)")->check(CLI::Range(1u, 256u));
    sub->add_option("-o,--output", a->output, "output folder (default: the sweep's 'output', else out/NAME)");
    sub->add_flag("--list", a->list, "print the job list as JSON and run nothing");
    sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
    sub->footer("Each job is one davn command over plain files, named by the hash of its inputs: a job whose\n"
                "output exists is up to date. Writes jobs.json (the job list) and index.json (every dataset\n"
                "with its parameters) in the output folder.");
    sub->callback([a] {
        auto spec = pipeline::load_sweep(a->file);
        if (!a->output.empty()) {
            spec.output_dir = a->output;
        }
        const auto plan = pipeline::plan_sweep(spec, traffic::sumo_version(),
                                               traffic::scenario_hash(traffic::default_scenario_dir()));
        if (a->list) {
            fmt::print("{}", pipeline::jobs_json(plan));
            return;
        }
        const auto self = std::filesystem::read_symlink("/proc/self/exe");
        const auto s = pipeline::run_sweep(spec, plan, self, a->jobs, !a->quiet);
        log("sweep {}: {} ran, {} reused, {} failed, {} skipped", spec.name, s.ran, s.reused, s.failed, s.skipped);
        for (const auto& d : s.datasets) {
            fmt::print("{}\n", d.string());
        }
        fmt::print("{}\n", (spec.output_dir / "index.json").string());
        if (s.failed > 0 || s.skipped > 0) {
            throw Error(fmt::format("sweep {}: {} job{} failed; see the logs above", spec.name, s.failed + s.skipped,
                                    s.failed + s.skipped == 1 ? "" : "s"));
        }
    });
}

} // namespace davn::cli
