// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/log.hpp"
#include "pipeline/trajectories.hpp"

#include <memory>
#include <optional>

namespace davn::cli {

namespace {

struct TrajectoriesArgs {
    std::string trace;
    std::string output;
    std::string policy;
    std::string config;
    std::vector<std::string> sets;
    std::optional<std::uint64_t> seed;
    bool force = false;
};

} // namespace

void add_trajectories(CLI::App& app) {
    auto a = std::make_shared<TrajectoriesArgs>();
    auto* sub = app.add_subcommand("trajectories",
                                   "write the UAV positions a policy gives over a trace, as a file that "
                                   "'davn replay --trajectories' takes");
    sub->add_option("TRACE", a->trace, "trace file made by 'davn ingest'")->required();
    sub->add_option("-o,--output", a->output, "trajectory file to write (.csv, or .h5)")->required();
    sub->add_option("--policy", a->policy,
                    "report, hover, random-waypoint or greedy (default: the config's trajectory.policy)");
    sub->add_option("--config", a->config, "TOML config (default: the report's values)");
    sub->add_option("--set", a->sets, "override one key, e.g. --set trajectory.pause_max_s=30 (repeatable)");
    sub->add_option("--seed", a->seed, "dataset seed of the policy's random streams (overrides the config's)");
    sub->add_flag("--force", a->force, "replace an existing output");
    sub->callback([a] {
        auto sets = a->sets;
        if (!a->policy.empty()) {
            sets.push_back("trajectory.policy=" + a->policy);
        }
        pipeline::TrajectoryExport o;
        o.trace = a->trace;
        o.output = a->output;
        o.config = effective_config(a->config, sets, a->seed);
        o.force = a->force;
        const auto r = pipeline::export_trajectories(o);
        log("trajectories: wrote {} ({} UAVs, policy {})", a->output, r.uavs, models::to_string(r.policy));
    });
}

} // namespace davn::cli
