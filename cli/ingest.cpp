// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "pipeline/ingest.hpp"
#include "pipeline/isolated.hpp"
#include "pipeline/validate.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace davn::cli {

namespace {

struct IngestArgs {
    std::string input;
    std::string collisions;
    std::string net;
    std::vector<std::string> emergency_types;
    std::string out;
    bool allow_truncated = false;
    bool force = false;
    unsigned threads = 0;
    bool if_missing = false;
};

} // namespace

bool keep_existing(const std::string& path, bool force, const char* flag, const char* keeping,
                   std::optional<OutputLock>& lock, const std::function<void(const std::string&)>& check,
                   bool others_make_it) {
    if (force) throw UsageError(fmt::format("{} and --force contradict each other", flag));
    std::error_code ec;
    if (const auto parent = std::filesystem::path(path).parent_path(); !parent.empty()) {
        std::filesystem::create_directories(parent, ec);
    }
    bool waited = false;
    lock.emplace(path, [&] {
        waited = true;
        log("davn: waiting for another writer of '{}'", path);
    });
    // An empty folder is none: an engine may make a job's folder before the job.
    if (!std::filesystem::exists(path, ec) || (std::filesystem::is_directory(path, ec) && std::filesystem::is_empty(path, ec)))
        return false;
    check(path);
    log("{} '{}'{}", keeping, path, waited || others_make_it ? ": another writer made it" : "");
    lock.reset();
    return true;
}

void check_h5_output(const std::string& path) {
    const auto r = pipeline::read_isolated_json(path, [&] {
        const auto report = pipeline::validate_file(path, true);
        if (report.violations.empty()) return nlohmann::json{{"violation", ""}};
        const auto& v = report.violations.front();
        return nlohmann::json{{"violation", fmt::format("{}: {}", v.where, v.what)}};
    });
    if (const auto v = r.at("violation").get<std::string>(); !v.empty()) {
        throw Error(fmt::format("'{}' exists but is not sound ({}); remove it to make it again", path, v));
    }
}

void add_ingest(CLI::App& app) {
    auto args = std::make_shared<IngestArgs>();
    auto* sub = app.add_subcommand(
        "ingest", "stream a run's FCD and collision output (or a FCD file of any origin) into a trace file");
    sub->add_option("INPUT", args->input,
                    "a run folder written by 'davn traffic', or an FCD file (.xml or .xml.gz)")
        ->required();
    sub->add_option("-o,--output", args->out, "the trace file to write (.h5)")->required();
    sub->add_option("--collisions", args->collisions, "SUMO collision output to include (FCD file input only)");
    sub->add_option("--net", args->net,
                    "the SUMO network (.net.xml) the FCD was recorded on: the trace's road, its lanes and area "
                    "(FCD file input only; a run folder brings its own). Without it the area is the vehicles' "
                    "extent and the trace has no lanes");
    sub->add_option("--emergency-type", args->emergency_types,
                    "a base vehicle type that counts as emergency (repeatable; FCD file input only)");
    sub->add_flag("--allow-truncated", args->allow_truncated,
                  "keep the complete timesteps of a FCD that was cut short (marks the trace truncated)");
    sub->add_flag("--force", args->force, "replace an existing output file");
    sub->add_flag("--if-missing", args->if_missing,
                  "keep an existing output and do nothing (a sweep's store, whose traces are named by the run "
                  "they come from); not with --force");
    sub->add_option("--threads", args->threads,
                    "parse the XML on this many threads (default 0: one per core; the trace is the same)")
        ->capture_default_str();
    sub->callback([args] {
        namespace fs = std::filesystem;
        std::optional<OutputLock> lock;
        if (args->if_missing &&
            keep_existing(args->out, args->force, "--if-missing", "davn ingest: keeping", lock, check_h5_output))
            return;
        pipeline::IngestOptions o;
        if (fs::is_directory(args->input)) {
            if (!args->collisions.empty() || !args->emergency_types.empty() || !args->net.empty())
                throw UsageError("--collisions, --emergency-type and --net apply to FCD file input; a run folder "
                                 "brings its own");
            o = pipeline::ingest_options_for_run(args->input);
        } else {
            if (!fs::exists(args->input)) throw Error(fmt::format("cannot read '{}': no such file or folder", args->input));
            o.fcd = args->input;
            o.collisions = args->collisions;
            o.net = args->net;
            o.emergency_types = args->emergency_types;
        }
        o.output = args->out;
        o.allow_truncated = args->allow_truncated;
        o.force = args->force;
        o.threads = args->threads;
        const auto r = pipeline::ingest_trace(o);
        const auto& s = r.summary;
        log("ingested {}: {} steps, {} records, {} vehicles, {} collisions in {:.2f} s ({:.0f} MB/s of XML){} -> {}",
            s.file_name, s.steps, s.records, r.vehicles, r.collisions, r.seconds,
            r.seconds > 0 ? static_cast<double>(s.xml_bytes) / 1e6 / r.seconds : 0.0,
            s.truncated ? " [truncated]" : "", o.output.string());
    });
}

} // namespace davn::cli
