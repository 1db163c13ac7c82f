// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/text.hpp"
#include "pipeline/ingest.hpp"
#include "pipeline/traffic.hpp"
#include "traffic/manifest.hpp"
#include "traffic/parameters.hpp"
#include "traffic/scenario.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace davn::cli {

namespace fs = std::filesystem;

namespace {

struct TrafficArgs {
    // Each parameter's flag as given (the table's text form), by name, and
    // the flags given.
    std::map<std::string, std::string, std::less<>> values;
    std::map<std::string, CLI::Option*, std::less<>> options;
    bool force = false;
    std::string out;
    std::string scenario;
    std::string expect_sumo;
    std::string expect_scenario;
    std::string trace;
    std::string trace_if_missing;
    bool if_missing = false;

    std::vector<std::string> given() const {
        std::vector<std::string> names;
        for (const auto& [name, option] : options)
            if (option->count() > 0) names.push_back(name);
        return names;
    }

    // The parameters of a run of `scenario`: UsageError for a flag of
    // another demand kind, or a missing one.
    traffic::Parameters parameters(const traffic::Scenario& scenario) const {
        traffic::check_demand(scenario, given());
        traffic::Parameters p;
        p.demand = scenario.demand;
        traffic::for_each_parameter(
            [&](const traffic::ParameterInfo& info, auto& v) {
                if (const auto it = values.find(info.name); it != values.end() && !it->second.empty())
                    traffic::parse_value(info, it->second, v);
            },
            p);
        return p;
    }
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

namespace {

// A run folder found in place of a --if-missing job's output must be this
// job's run: its manifest ok and of the same inputs (as the plan expects
// them: SUMO's version and the scenario's hash, when given).
void check_run(const std::string& dir, const traffic::RunOptions& run) {
    const auto m = traffic::read_manifest(dir);
    traffic::RunInputs expected = m.inputs;
    expected.parameters = run.parameters;
    if (!run.expect_sumo_version.empty()) expected.sumo_version = run.expect_sumo_version;
    if (!run.expect_scenario_sha256.empty()) expected.scenario_sha256 = run.expect_scenario_sha256;
    if (traffic::job_key(expected) != m.job) {
        throw Error(fmt::format("'{}' holds another run (its manifest's job key is {}, this one's {}); remove it to "
                                "make this one",
                                dir, m.job, traffic::job_key(expected)));
    }
}

} // namespace

void add_traffic(CLI::App& app) {
    auto args = std::make_shared<TrafficArgs>();
    auto* sub = app.add_subcommand(
        "traffic", "run SUMO on a scenario (default: the report's ring) for one density, scale or rate and one "
                   "seed; record the run (fcd.xml.gz, collisions.xml, manifest.json) in RUN_DIR");
    const traffic::Parameters defaults;
    traffic::for_each_parameter(
        [&](const traffic::ParameterInfo& info, const auto& fallback) {
            auto& value = args->values[std::string(info.name)];
            auto* option = sub->add_option(fmt::format("--{}", info.name), value, std::string(info.help));
            args->options[std::string(info.name)] = option;
            // The seed is every run's; the demand's own parameter is checked
            // against the scenario (check_demand).
            if (info.required && info.demands == traffic::every_demand) option->required();
            if (!info.required) {
                value = traffic::value_text(fallback);
                option->capture_default_str();
            }
        },
        defaults);
    sub->add_flag("--force", args->force, "replace an existing RUN_DIR");
    sub->add_option("--scenario", args->scenario,
                    "scenario folder of SUMO inputs, docs/SCENARIOS.md (default: scenarios/ring of davn's data "
                    "folder, see DAVN_DATA_DIR)");
    sub->add_option("-o,--output", args->out, "the run folder to create")->required();
    sub->add_option("--expect-sumo", args->expect_sumo,
                    "fail unless SUMO reports this version (a planned job's, as 'sumo --version' prints it)");
    sub->add_option("--expect-scenario", args->expect_scenario,
                    "fail unless the scenario's hash is this sha256 (a planned job's)");

    sub->add_option("--trace", args->trace,
                    "also make the trace of the run (.h5) from SUMO's FCD as it is written: the trace `davn "
                    "ingest RUN_DIR` would make, ready when SUMO ends (--force replaces it too)");

    sub->add_flag("--if-missing", args->if_missing,
                  "keep RUN_DIR when it holds this run already (its manifest says so), waiting while another "
                  "writer makes it (a sweep's store); not with --force");
    sub->add_option("--trace-if-missing", args->trace_if_missing,
                    "as --trace, unless the file exists: then it is kept (a sweep's store, whose traces are named "
                    "by the run they come from); not with --force")
        ->excludes("--trace");

    sub->callback([args] {
        pipeline::TrafficOptions o;
        const auto scenario = traffic::load_scenario(args->scenario.empty() ? traffic::default_scenario_dir()
                                                                            : fs::path(args->scenario));
        o.run.parameters = args->parameters(scenario);
        o.run.force = args->force;
        o.run.run_dir = args->out;
        o.run.scenario = scenario;
        o.run.expect_sumo_version = args->expect_sumo;
        o.run.expect_scenario_sha256 = args->expect_scenario;
        o.run.command_line = command_line();
        // The run folder's lock before the trace's, always in this order
        // (an ingest locks only the trace): two writers never wait on each other.
        std::optional<OutputLock> run_lock, trace_lock;
        if (args->if_missing) {
            if (keep_existing(args->out, args->force, "--if-missing", "davn traffic: keeping", run_lock,
                              [&](const std::string& dir) { check_run(dir, o.run); }, true)) {
                // A run kept without its trace (its writer died before the trace's rename): made from the run,
                // as engines count on the traffic job for it.
                if (!args->trace_if_missing.empty() &&
                    !keep_existing(args->trace_if_missing, false, "--trace-if-missing", "davn traffic: keeping the trace",
                                   trace_lock, check_h5_output)) {
                    auto in = pipeline::ingest_options_for_run(args->out);
                    in.output = args->trace_if_missing;
                    pipeline::ingest_trace(in);
                }
                return;
            }
        } else {
            // The lock lies beside the run folder: its parent first, as the run makes it.
            if (const auto parent = fs::path(args->out).lexically_normal().parent_path(); !parent.empty()) {
                std::error_code ec;
                fs::create_directories(parent, ec);
            }
            run_lock.emplace(args->out, [&] { log("davn: waiting for another writer of '{}'", args->out); });
        }
        if (!args->trace_if_missing.empty() &&
            !keep_existing(args->trace_if_missing, args->force, "--trace-if-missing", "davn traffic: keeping the trace",
                           trace_lock, check_h5_output))
            args->trace = args->trace_if_missing;
        o.trace = args->trace;
        std::optional<pipeline::TrafficResult> made;
        try {
            made = pipeline::run_traffic(o);
        } catch (const MadeMeanwhile&) {
            // Where locks are not honoured, another writer may commit first: its run is this job's.
            if (!args->if_missing) throw;
            check_run(args->out, o.run);
            log("davn traffic: keeping '{}': another writer made it", args->out);
            return;
        }
        const auto& result = *made;
        const auto& r = result.run;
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
        const auto vehicles = scenario.demand == traffic::Demand::scale
                                  ? std::string("vehicles of the scenario's routes")
                                  : fmt::format("{} vehicles ({} ordinary, {} aggressive, {} emergency)",
                                                r.counts.total, r.counts.ordinary, r.counts.aggressive,
                                                r.counts.emergency);
        log("davn traffic: scenario '{}', {}, {} collision records, {:.1f} s wall; run in '{}'", scenario.name,
            vehicles, r.collisions, r.wall_time_s, r.run_dir.string());
        if (const auto& t = result.trace) {
            log("davn traffic: trace of {} steps, {} records, {} vehicles{} ready {:.2f} s after sumo ended -> {}",
                t->summary.steps, t->summary.records, t->vehicles,
                result.trace_read_again ? " (read again from the stored FCD)" : "", result.trace_latency_s,
                args->trace);
        }
    });
}

} // namespace davn::cli
