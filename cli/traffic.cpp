// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "pipeline/traffic.hpp"

#include <fmt/format.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace davn::cli {

namespace {

struct TrafficArgs {
    double density = 0.0;
    std::uint64_t seed = 0;
    std::string duration = "3600";
    std::string warmup = "0";
    double aggressive = 0.15;
    double emergency = 0.03;
    bool force = false;
    std::string out;
    std::string scenario;
};

// The full command line, as the kernel holds it (main keeps argv to itself).
std::vector<std::string> command_line() {
    std::vector<std::string> words;
    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    std::string word;
    while (std::getline(in, word, '\0')) {
        words.push_back(word);
    }
    return words;
}

} // namespace

void add_traffic(CLI::App& app) {
    auto args = std::make_shared<TrafficArgs>();
    auto* sub = app.add_subcommand(
        "traffic", "run SUMO on the ring scenario for one density and seed; record the run "
                   "(fcd.xml.gz, collisions.xml, manifest.json) in RUN_DIR");
    sub->add_option("--density", args->density, "vehicles per km of road, all lanes together")
        ->required();
    sub->add_option("--seed", args->seed, "seed for SUMO and for the placement of vehicle kinds")
        ->required();
    sub->add_option("--duration", args->duration,
                    "recorded seconds, a multiple of the 0.4 s step")
        ->capture_default_str();
    sub->add_option("--warmup", args->warmup,
                    "seconds simulated before recording starts (the FCD then begins at this "
                    "time), a multiple of 0.4")
        ->capture_default_str();
    sub->add_option("--aggressive", args->aggressive, "share of aggressive drivers")
        ->capture_default_str();
    sub->add_option("--emergency", args->emergency, "share of emergency vehicles")
        ->capture_default_str();
    sub->add_flag("--force", args->force, "replace an existing RUN_DIR");
    sub->add_option("--scenario", args->scenario,
                    "scenario folder (default: the source tree's data/scenarios/ring)");
    sub->add_option("-o,--output", args->out, "the run folder to create")->required();

    sub->callback([args] {
        pipeline::TrafficOptions o;
        o.density_veh_per_km = args->density;
        o.seed = args->seed;
        o.duration_ms = pipeline::parse_seconds_ms(args->duration, "--duration");
        o.warmup_ms = pipeline::parse_seconds_ms(args->warmup, "--warmup");
        o.aggressive_share = args->aggressive;
        o.emergency_share = args->emergency;
        o.force = args->force;
        o.run_dir = args->out;
        o.scenario_dir = args->scenario;
        o.command_line = command_line();
        const auto r = pipeline::run_traffic(o);
        if (!r.ok) {
            log("davn traffic: the run failed: {}", r.failure);
            if (!r.log_tail.empty()) {
                log("last lines of the run's log:");
                for (const auto& line : r.log_tail) {
                    log("  {}", line);
                }
            }
            throw Error(fmt::format("traffic run failed ({}); kept for diagnosis as '{}'",
                                    r.failure, r.run_dir.string()));
        }
        log("davn traffic: {} vehicles ({} ordinary, {} aggressive, {} emergency), {} collision "
            "records, {:.1f} s wall; run in '{}'",
            r.counts.total, r.counts.ordinary, r.counts.aggressive, r.counts.emergency,
            r.collisions, r.wall_time_s, r.run_dir.string());
    });
}

} // namespace davn::cli
