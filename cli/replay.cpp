// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/log.hpp"
#include "pipeline/replay.hpp"

#include <chrono>
#include <memory>
#include <optional>

namespace davn::cli {

namespace {

struct ReplayArgs {
    std::string trace;
    std::string output;
    std::string config;
    std::string trajectories;
    std::vector<std::string> sets;
    std::optional<std::uint64_t> seed;
    bool per_vehicle = false;
    bool force = false;
    bool quiet = false;
    bool if_missing = false;
};

} // namespace

// The user's config: file (or defaults), then --set, then --seed, then
// --trajectories. The replay validates it, layered over the trace's
// scenario (pipeline/scenario.hpp).
pipeline::Config effective_config(const std::string& file, const std::vector<std::string>& sets,
                                  std::optional<std::uint64_t> seed, const std::string& trajectories) {
    auto config = file.empty() ? pipeline::Config{} : pipeline::load_config(file);
    for (const auto& s : sets) {
        pipeline::apply_override(config, s);
    }
    if (seed) {
        config.seed = *seed;
    }
    if (!trajectories.empty()) {
        pipeline::fly_trajectory_file(config, trajectories);
    }
    return config;
}

void add_replay(CLI::App& app) {
    auto a = std::make_shared<ReplayArgs>();
    auto* sub = app.add_subcommand("replay", "replay a trace against the UAVs and write a dataset (schemas/dataset-v2)");
    sub->add_option("TRACE", a->trace, "trace file made by 'davn ingest'")->required();
    sub->add_option("-o,--output", a->output, "dataset file to write (.h5)")->required();
    sub->add_option("--config", a->config, "TOML config (default: the report's values, data/configs/report.toml)");
    sub->add_option("--set", a->sets, "override one key, e.g. --set uav.range_m=400 (repeatable)");
    sub->add_option("--seed", a->seed, "dataset seed (overrides the config's seed)");
    sub->add_option("--trajectories", a->trajectories,
                    "the UAVs' positions at every step from a file (CSV time,uav,x,y,z or HDF5 /time, /position; "
                    "docs/PLACEMENT.md) instead of the config's trajectory.policy; it sets the UAV count");
    sub->add_flag("--per-vehicle", a->per_vehicle, "also store serving UAV, SINR, rate and delay per trace record");
    sub->add_flag("--force", a->force, "replace an existing output");
    sub->add_flag("--if-missing", a->if_missing,
                  "keep an existing output (a sweep's store names datasets by what makes them), waiting while "
                  "another writer makes it; not with --force");
    sub->add_flag("-q,--quiet", a->quiet, "no progress output");
    sub->callback([a] {
        std::optional<OutputLock> lock;
        if (a->if_missing &&
            keep_existing(a->output, a->force, "--if-missing", "davn replay: keeping", lock, check_h5_output, true))
            return;
        pipeline::ReplayOptions opt;
        opt.trace = a->trace;
        opt.output = a->output;
        opt.trajectories = a->trajectories;
        opt.config = effective_config(a->config, a->sets, a->seed, a->trajectories);
        opt.per_vehicle = a->per_vehicle;
        opt.force = a->force;
        opt.progress = !a->quiet;
        const auto start = std::chrono::steady_clock::now();
        const auto r = pipeline::replay(opt);
        if (!a->quiet) {
            log("replay: wrote {} ({} steps, {} records, {} collision events) in {:.2f} s", a->output, r.steps,
                r.records, r.collisions,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
    });
}

} // namespace davn::cli
