// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/text.hpp"
#include "ingest/source.hpp"
#include "pipeline/ingest.hpp"
#include "traffic/fcd_stream.hpp"
#include "traffic/run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace davn::cli {

namespace {

struct TrafficArgs {
    traffic::Parameters parameters;
    std::string duration = "3600";
    std::string warmup = "0";
    bool force = false;
    std::string out;
    std::string scenario;
    std::string expect_sumo;
    std::string expect_scenario;
    std::string trace;
    std::string trace_if_missing;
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
    sub->add_option("--density", args->parameters.density_veh_per_km, "vehicles per km of road, all lanes together")
        ->required();
    sub->add_option("--seed", args->parameters.seed, "seed for SUMO and for the placement of vehicle kinds")
        ->required();
    sub->add_option("--duration", args->duration,
                    "recorded seconds, a multiple of the 0.4 s step")
        ->capture_default_str();
    sub->add_option("--warmup", args->warmup,
                    "seconds simulated before recording starts (the FCD then begins at this "
                    "time), a multiple of 0.4")
        ->capture_default_str();
    sub->add_option("--aggressive", args->parameters.aggressive_share, "share of aggressive drivers")
        ->capture_default_str();
    sub->add_option("--emergency", args->parameters.emergency_share, "share of emergency vehicles")
        ->capture_default_str();
    sub->add_flag("--force", args->force, "replace an existing RUN_DIR");
    sub->add_option("--scenario", args->scenario,
                    "scenario folder (default: scenarios/ring of davn's data folder, see DAVN_DATA_DIR)");
    sub->add_option("-o,--output", args->out, "the run folder to create")->required();
    sub->add_option("--expect-sumo", args->expect_sumo,
                    "fail unless SUMO reports this version (a planned job's, as 'sumo --version' prints it)");
    sub->add_option("--expect-scenario", args->expect_scenario,
                    "fail unless the scenario's hash is this sha256 (a planned job's)");

    sub->add_option("--trace", args->trace,
                    "also make the trace of the run (.h5) from SUMO's FCD as it is written: the trace `davn "
                    "ingest RUN_DIR` would make, ready when SUMO ends (--force replaces it too)");

    sub->add_option("--trace-if-missing", args->trace_if_missing,
                    "as --trace, unless the file exists: then it is kept (a sweep's store, whose traces are named "
                    "by the run they come from); not with --force")
        ->excludes("--trace");

    sub->callback([args] {
        traffic::RunOptions o;
        o.parameters = args->parameters;
        o.parameters.duration_ms = parse_seconds_ms(args->duration, "--duration");
        o.parameters.warmup_ms = parse_seconds_ms(args->warmup, "--warmup");
        o.force = args->force;
        o.run_dir = args->out;
        o.scenario_dir = args->scenario;
        o.expect_sumo_version = args->expect_sumo;
        o.expect_scenario_sha256 = args->expect_scenario;
        o.command_line = command_line();
        std::optional<pipeline::LiveIngest> live;
        if (!args->trace_if_missing.empty() &&
            !keep_existing(args->trace_if_missing, args->force, "--trace-if-missing", "davn traffic: keeping the trace"))
            args->trace = args->trace_if_missing;
        if (!args->trace.empty()) {
            namespace fs = std::filesystem;
            const auto run = fs::absolute(args->out).lexically_normal();
            const auto trace = fs::absolute(args->trace).lexically_normal();
            if (trace == run || trace.string().starts_with((run / "").string()))
                throw UsageError(fmt::format("--trace '{}' lies inside RUN_DIR '{}': put it beside the run",
                                             args->trace, args->out));
            o.fcd_tap = std::make_shared<ingest::ByteQueue>();
            live.emplace(args->trace, args->force, std::filesystem::path(args->out) / traffic::fcd_file_name, o.fcd_tap);
        }
        const auto r = traffic::run_traffic(o);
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
        if (live) {
            const auto t = live->finish(r.run_dir);
            const auto after = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.sumo_ended).count();
            log("davn traffic: trace of {} steps, {} records, {} vehicles{} ready {:.2f} s after sumo ended -> {}",
                t.summary.steps, t.summary.records, t.vehicles,
                live->read_again() ? " (read again from the stored FCD)" : "", after, args->trace);
        }
    });
}

} // namespace davn::cli
