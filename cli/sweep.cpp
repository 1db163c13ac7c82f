// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/process.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/slurm.hpp"
#include "pipeline/sweep.hpp"
#include "traffic/sumo.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace davn::cli {

namespace fs = std::filesystem;

namespace {

struct SweepArgs {
    std::string file;
    unsigned jobs = 1;
    std::string output;
    std::string store;
    bool plan = false;
    bool slurm_array = false;
    unsigned max_array = 1000;
    bool index = false;
    bool status = false;
    bool list = false;
    bool quiet = false;
};

const char* found_word(pipeline::Found f) {
    switch (f) {
    case pipeline::Found::done: return "done";
    case pipeline::Found::running: return "running";
    case pipeline::Found::failed: return "failed";
    case pipeline::Found::missing: break;
    }
    return "to run";
}

void print_status(const pipeline::PlanStatus& s, const std::string& name) {
    for (const auto& m : s.removed) log("sweep: {}", m);
    fmt::print("sweep {}: {} jobs: {} done, {} running, {} failed, {} to run\n", name, s.jobs.size(), s.done,
               s.running, s.failed, s.missing);
}

} // namespace

void add_sweep(CLI::App& app) {
    auto a = std::make_shared<SweepArgs>();
    auto* sub = app.add_subcommand("sweep", "run a grid of traffic runs and replays, reusing every stored result");
    sub->add_option("SWEEP", a->file,
                    "sweep file (TOML), e.g. data/configs/default-sweep.toml; for --index, --status and --list "
                    "also a planned folder's jobs.json")
        ->required();
    sub->add_option("-j,--jobs", a->jobs, "jobs to run at once (default 1)")->check(CLI::Range(1u, 256u));
    sub->add_option("-o,--output", a->output,
                    "output folder (default: the sweep's 'output', resolved against the sweep file's folder, "
                    "else out/NAME)");
    sub->add_option("--store", a->store, "store folder for runs, traces, configs and datasets (default: the "
                                         "sweep's 'store', else the output folder)");
    auto* plan_flag = sub->add_flag("--plan", a->plan, "write the plan (configs, jobs.json) and run nothing");
    sub->add_flag("--slurm-array", a->slurm_array, "with --plan: also write Slurm job-array scripts under slurm/")
        ->needs(plan_flag);
    sub->add_option("--max-array-size", a->max_array,
                    "with --slurm-array: most tasks per array (below the cluster's MaxArraySize)")
        ->check(CLI::Range(1u, 4000000u))
        ->capture_default_str()
        ->needs("--slurm-array");
    sub->add_flag("--index", a->index, "rebuild index.json from the outputs present; name what is missing");
    sub->add_flag("--status", a->status, "count the jobs done, running, failed and to run");
    sub->add_flag("--list", a->list, "list the jobs, each marked done, running, failed or to run");
    sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
    sub->footer("Each job is one davn command over plain files, named by the hash of its inputs: a job whose\n"
                "output exists is up to date. The output folder holds jobs.json (the plan, docs/JOBS.md),\n"
                "index.json (every dataset with its parameters), logs/ and sweep/; the store holds runs/,\n"
                "traces/, configs/ and datasets/. --status, --index and a run remove what killed jobs left.");
    sub->callback([a] {
        const int modes = int(a->plan) + int(a->index) + int(a->status) + int(a->list);
        if (modes > 1) throw UsageError("give one of --plan, --index, --status and --list");
        const auto self = this_program();

        pipeline::SweepPlan plan;
        std::optional<pipeline::SweepSpec> spec;
        fs::path out;
        if (fs::path(a->file).extension() == ".json") {
            // A planned folder's own plan: what an engine ran, without the sweep file.
            if (a->plan || modes == 0) {
                throw UsageError(fmt::format("'{}' is a plan: give the sweep file to plan or run a sweep", a->file));
            }
            if (!a->output.empty() || !a->store.empty()) {
                throw UsageError("a plan (jobs.json) fixes its folders: -o and --store need the sweep file");
            }
            plan = pipeline::read_plan(a->file);
            out = fs::path(a->file).parent_path();
            if (out.empty()) out = ".";
        } else {
            spec = pipeline::load_sweep(a->file);
            if (!a->output.empty()) spec->output_dir = a->output;
            if (!a->store.empty()) spec->store_dir = a->store;
            const auto sumo = traffic::sumo_version();
            plan = pipeline::plan_sweep(*spec, sumo, spec->scenario_sha256);
            out = spec->output_dir;
            if (a->status || a->list || a->index) {
                pipeline::check_sweep_folder(out, plan.name);  // --plan and a run check in write_plan
            }
        }

        if (a->plan) {
            pipeline::write_plan(*spec, plan, self);
            if (a->slurm_array) {
                for (const auto& f : pipeline::write_slurm_arrays(out, plan, self, a->max_array)) {
                    fmt::print("{}\n", f.string());
                }
            }
            fmt::print("{}\n", (out / "jobs.json").string());
            return;
        }
        if (a->status || a->list || a->index) {
            const auto s = pipeline::plan_status(out, plan);
            if (a->list) {
                for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
                    const auto& j = plan.jobs[i];
                    fmt::print("{:<8} {:<7} {}  {}\n", found_word(s.jobs[i]), j.kind, j.output.string(), j.label);
                }
            }
            print_status(s, plan.name);
            if (a->index) {
                for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
                    if (s.jobs[i] == pipeline::Found::failed) {
                        log("sweep: {} failed; log {}", plan.jobs[i].label, (out / plan.jobs[i].log()).string());
                    } else if (s.jobs[i] != pipeline::Found::done) {
                        log("sweep: {} {}: no {}", plan.jobs[i].label, found_word(s.jobs[i]),
                            plan.jobs[i].output.string());
                    }
                }
                const auto listed = pipeline::write_index(out, plan, s);
                fmt::print("{} ({} datasets)\n", (out / "index.json").string(), listed.size());
                if (s.done < s.jobs.size()) {
                    throw Error(fmt::format("sweep {}: {} of {} jobs are not done", plan.name,
                                            s.jobs.size() - s.done, s.jobs.size()));
                }
            }
            return;
        }
        const auto s = pipeline::run_sweep(*spec, plan, self, a->jobs, !a->quiet);
        log("sweep {}: {} ran, {} reused, {} failed, {} skipped", spec->name, s.ran, s.reused, s.failed, s.skipped);
        for (const auto& d : s.datasets) {
            fmt::print("{}\n", d.string());
        }
        fmt::print("{}\n", (out / "index.json").string());
        if (s.failed > 0 || s.skipped > 0) {
            throw Error(fmt::format("sweep {}: {}; see the logs above", spec->name, pipeline::failures_text(s)));
        }
    });
}

} // namespace davn::cli
