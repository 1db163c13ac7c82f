// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/process.hpp"
#include "pipeline/benchmark.hpp"
#include "pipeline/sweep.hpp"
#include "traffic/sumo.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>

namespace davn::cli {

namespace fs = std::filesystem;

namespace {

struct MakeArgs {
    std::string task, output, store;
    unsigned jobs = 1;
    bool plan = false, quiet = false;
};

struct ScoreArgs {
    std::string dir, submission, name;
    bool json = false;
};

void add_make(CLI::App& parent) {
    auto a = std::make_shared<MakeArgs>();
    auto* sub = parent.add_subcommand("make", "make a task's traces and the baselines' datasets, and DIR/task.json");
    sub->add_option("TASK", a->task, "task file, or the name of one of davn's (ring, ring-quick, highway: "
                                     "data/benchmarks/NAME.toml)")
        ->required();
    sub->add_option("-o,--output", a->output, "benchmark folder")->required();
    sub->add_option("--store", a->store, "store folder for runs, traces, configs and datasets (default: the folder)");
    sub->add_option("-j,--jobs", a->jobs, "jobs to run at once (default 1)")->check(CLI::Range(1u, 256u));
    sub->add_flag("--plan", a->plan, "write the sweep's plan (DIR/jobs.json) and task.json, run nothing: an engine "
                                     "(Snakemake, Slurm; docs/JOBS.md) runs it");
    sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
    sub->footer("The task becomes a sweep (DIR/sweep.toml over DIR/task-config.toml): one SUMO run per demand value\n"
                "and traffic seed of its splits, each replayed with every baseline policy. DIR/task.json lists\n"
                "every trace (name, split, path) and baseline dataset; docs/BENCHMARK.md.");
    sub->callback([a] {
        const auto task = pipeline::load_task(pipeline::find_task(a->task));
        const fs::path dir = a->output;
        fs::create_directories(dir);
        write_file_atomically(dir / "task-config.toml", task.replay_toml);
        write_file_atomically(dir / "sweep.toml", pipeline::task_sweep_text(task));
        auto spec = pipeline::load_sweep(dir / "sweep.toml");
        if (!a->store.empty()) spec.store_dir = a->store;
        const auto plan = pipeline::plan_sweep(spec, traffic::sumo_version(), spec.scenario_sha256);
        const auto self = this_program();
        const auto record = pipeline::task_record(task, spec, plan);
        if (a->plan) {
            pipeline::write_plan(spec, plan, self);
            write_file_atomically(dir / "task.json", record.dump(2) + "\n");
            fmt::print("{}\n{}\n", (dir / "jobs.json").string(), (dir / "task.json").string());
            return;
        }
        const auto s = pipeline::run_sweep(spec, plan, self, a->jobs, !a->quiet);
        log("benchmark {}: {} ran, {} reused, {} failed, {} skipped", task.name, s.ran, s.reused, s.failed, s.skipped);
        if (s.failed > 0 || s.skipped > 0) {
            throw Error(fmt::format("benchmark {}: {}; see the logs above", task.name, pipeline::failures_text(s)));
        }
        write_file_atomically(dir / "task.json", record.dump(2) + "\n");
        fmt::print("{}\n", (dir / "task.json").string());
    });
}

void add_score_board(CLI::App& parent) {
    auto a = std::make_shared<ScoreArgs>();
    auto* sub = parent.add_subcommand("score", "score a submission over a task's test traces, beside the baselines");
    sub->add_option("DIR", a->dir, "benchmark folder made by 'davn benchmark make'")->required();
    sub->add_option("SUBMISSION", a->submission,
                    "folder with NAME.csv or NAME.h5 (a trajectory file, docs/PLACEMENT.md) for every test trace; "
                    "without it, the baselines' board");
    sub->add_option("--name", a->name, "the entry's name on the board (default: the folder's name)");
    sub->add_flag("--json", a->json, "JSON for programs instead of Markdown");
    sub->callback([a] {
        if (a->submission.empty() && !a->name.empty()) throw UsageError("--name names a submission: give its folder");
        const auto task = pipeline::read_task_record(a->dir);
        std::optional<pipeline::LeaderRow> submission;
        if (!a->submission.empty()) {
            // By default the folder's own name, also for "." or "sub/".
            auto folder = fs::absolute(a->submission).lexically_normal();
            if (folder.filename().empty()) folder = folder.parent_path();
            const auto name = a->name.empty() ? folder.filename().string() : a->name;
            submission = pipeline::leader_row(task, name, false, pipeline::score_submission(task, a->submission));
        }
        std::vector<pipeline::LeaderRow> rows;
        if (submission) rows.push_back(*submission);
        for (const auto& [policy, datasets] : task.baselines) {
            rows.push_back(pipeline::leader_row(task, policy, true, pipeline::score_baseline(task, policy)));
        }
        pipeline::rank_rows(task, rows);
        fmt::print("{}", a->json ? pipeline::leaderboard_json(task, submission, rows)
                                 : pipeline::leaderboard_markdown(task, rows));
    });
}

} // namespace

void add_benchmark(CLI::App& app) {
    auto* sub = app.add_subcommand("benchmark", "placement benchmarks: fixed tasks, baselines and leaderboards");
    sub->require_subcommand(1);
    add_make(*sub);
    add_score_board(*sub);
}

} // namespace davn::cli
