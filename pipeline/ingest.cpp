// SPDX-License-Identifier: MIT
#include "pipeline/ingest.hpp"

#include "common/files.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/sha256.hpp"
#include "ingest/collisions.hpp"
#include "ingest/net.hpp"
#include "ingest/source.hpp"
#include "pipeline/traffic.hpp"
#include "traffic/manifest.hpp"
#include "traffic/run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <iterator>
#include <set>
#include <pthread.h>
#include <thread>

namespace davn::pipeline {

namespace fs = std::filesystem;

namespace {

bool looks_like_emergency(std::string type) {
    std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return std::tolower(c); });
    for (const char* word : {"emergency", "ambulance", "police", "fire", "rescue"}) {
        if (type.find(word) != std::string::npos) return true;
    }
    return false;
}

// Blocking (D25) needs emergency vehicles: say so when none were named.
void warn_no_emergency_types(const ingest::FcdReader& reader) {
    std::set<std::string> present(reader.vehicle_types().begin(), reader.vehicle_types().end());
    present.erase("");
    std::vector<std::string> suspects;
    std::copy_if(present.begin(), present.end(), std::back_inserter(suspects), looks_like_emergency);
    warn("no emergency vehicle types given (--emergency-type): blocking times will be 0 in datasets made from this "
         "trace; the FCD's vehicle types are {}{}",
         present.empty() ? std::string("none") : fmt::format("{}", fmt::join(present, ", ")),
         suspects.empty() ? std::string()
                          : fmt::format("; {} look{} like emergency vehicles (--emergency-type {})",
                                        fmt::join(suspects, ", "), suspects.size() == 1 ? "s" : "",
                                        fmt::join(suspects, " --emergency-type ")));
}

// Risky and blocking times (D24, D25) need each vehicle's leader.
void warn_no_leader() {
    warn("the FCD has no leader attributes (leaderID, leaderSpeed, leaderGap): risky and blocking times will be NaN "
         "in datasets made from this trace; SUMO writes them with --fcd-output.max-leader-distance DIST");
}

// A trace without a network: its area is what the vehicles covered.
void warn_no_network(const IngestOptions& options, const Area& a) {
    const auto extent = fmt::format("the trace's area is the vehicles' extent, x {} to {} m, y {} to {} m, and it "
                                    "has no lanes",
                                    a.x_min_m, a.x_max_m, a.y_min_m, a.y_max_m);
    if (options.manifest_sha256.empty()) {
        warn("no network given: {}; give --net NET for the road", extent);
    } else {
        warn("run folder '{}' holds no network ({} or {}): {}", options.fcd.parent_path().string(),
             traffic::network_file_name, traffic::legacy_network_file_name, extent);
    }
}

} // namespace

IngestOptions ingest_options_for_run(const fs::path& run_dir) {
    const auto manifest = traffic::read_manifest(run_dir);  // refuses a run that is not "ok"
    IngestOptions o;
    for (const char* name : {"fcd.xml.gz", "fcd.xml"}) {
        if (fs::exists(run_dir / name)) {
            o.fcd = run_dir / name;
            break;
        }
    }
    if (o.fcd.empty())
        throw Error(fmt::format("cannot ingest run '{}': it holds neither fcd.xml.gz nor fcd.xml", run_dir.string()));
    if (fs::exists(run_dir / "collisions.xml")) o.collisions = run_dir / "collisions.xml";
    for (const char* name : {traffic::network_file_name, traffic::legacy_network_file_name}) {
        if (fs::exists(run_dir / name)) {
            o.net = run_dir / name;
            break;
        }
    }
    // Emergency vehicles are those whose vType has vClass="emergency", in
    // the route and type files the manifest lists.
    for (const auto& [name, digest] : manifest.files) {
        // What SUMO read: the run's own files and the scenario's top level
        // (a scenario's subfolders are kept, not given to SUMO).
        const auto in = name.starts_with("scenario/") ? name.substr(9) : name;
        if (in.find('/') != std::string::npos) continue;
        if (name.ends_with(".rou.xml") || name.ends_with(".add.xml")) o.type_files.push_back(run_dir / name);
    }
    for (const auto& t : manifest.emergency_types) o.emergency_types.push_back(t);
    o.manifest_sha256 = sha256_file(run_dir / "manifest.json");
    o.traffic = manifest.inputs;
    return o;
}

namespace {

// Emergency types named and found in the options' type files, once each.
std::vector<std::string> emergency_types_of(const IngestOptions& options) {
    auto types = options.emergency_types;
    for (const auto& t : ingest::emergency_types(options.type_files))
        if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);
    return types;
}

std::optional<ingest::CollisionLog> collisions_of(const IngestOptions& options) {
    if (options.collisions.empty()) return std::nullopt;
    return ingest::read_collisions(options.collisions);
}

std::optional<Road> road_of(const IngestOptions& options) {
    if (options.net.empty()) return std::nullopt;
    return ingest::read_net_road(options.net);
}

ingest::FcdOptions fcd_options(const IngestOptions& options) {
    ingest::FcdOptions fo;
    fo.allow_truncated = options.allow_truncated;
    fo.chunk_bytes = options.chunk_bytes;
    fo.threads = options.threads;
    return fo;
}

// Completes a trace whose FCD has been read: the one ending of both ways in.
IngestResult complete(const IngestOptions& options, const std::vector<std::string>& types,
                      const std::optional<ingest::CollisionLog>& collisions, std::optional<Road> road,
                      ingest::FcdReader& reader, formats::TraceWriter& writer, AtomicOutput& out) {
    IngestResult r;
    formats::TraceWriter::Ending ending;
    if (collisions) {
        ending.collisions = ingest::join_collisions(*collisions, reader);
        ending.collisions_file = collisions->file_name;
        ending.collisions_sha256 = collisions->sha256;
    }
    ending.emergency_types = types;
    ending.manifest_sha256 = options.manifest_sha256;
    if (options.traffic) ending.traffic = run_record(*options.traffic);
    const bool network = road.has_value();
    ending.road = std::move(road);
    r.content_hash = writer.finish(reader, std::move(ending));
    out.commit();
    if (types.empty()) {
        warn_no_emergency_types(reader);
    }
    if (!(reader.summary().present & ingest::attr_leader)) warn_no_leader();
    if (!network) warn_no_network(options, writer.road().area);
    r.summary = reader.summary();
    r.vehicles = reader.vehicle_ids().size();
    r.lanes = reader.lane_ids().size();
    r.collisions = collisions ? collisions->rows.size() : 0;
    return r;
}

} // namespace

IngestResult ingest_trace(const IngestOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const auto types = emergency_types_of(options);
    // Collisions first: a bad collision file fails before the long part.
    const auto collisions = collisions_of(options);
    auto road = road_of(options);
    AtomicOutput out(options.output, options.force);
    ingest::FcdReader reader(options.fcd, fcd_options(options));
    formats::TraceWriter writer(out.temp_path(), options.storage);
    reader.read(writer);
    auto r = complete(options, types, collisions, std::move(road), reader, writer, out);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

struct LiveIngest::Impl {
    std::filesystem::path output;
    bool force = false;
    std::chrono::steady_clock::time_point start;
    std::shared_ptr<ingest::ByteQueue> fcd;
    AtomicOutput out;
    std::optional<ingest::FcdReader> reader;
    std::optional<formats::TraceWriter> writer;
    std::thread parser;
    std::exception_ptr failure;
    bool again = false;

    Impl(std::filesystem::path o, bool f, std::shared_ptr<ingest::ByteQueue> q)
        : output(std::move(o)), force(f), start(std::chrono::steady_clock::now()), fcd(std::move(q)),
          out(output, force) {}
};

LiveIngest::LiveIngest(std::filesystem::path output, bool force, std::filesystem::path fcd_path,
                       std::shared_ptr<ingest::ByteQueue> fcd)
    : m_impl(std::make_unique<Impl>(std::move(output), force, fcd)) {
    auto& m = *m_impl;
    // The options a run folder's ingest uses (ingest_options_for_run).
    const IngestOptions defaults;
    m.reader.emplace(std::move(fcd_path), fcd, fcd_options(defaults));
    m.writer.emplace(m.out.temp_path(), defaults.storage);
    m.parser = std::thread([impl = m_impl.get()] {
        pthread_setname_np(pthread_self(), "davn-trace");
        try {
            impl->reader->read(*impl->writer);
        } catch (...) {
            impl->failure = std::current_exception();
            impl->fcd->give_up();
        }
    });
}

LiveIngest::~LiveIngest() {
    if (m_impl->parser.joinable()) {
        m_impl->fcd->give_up();
        m_impl->fcd->abort("the run ended");
        m_impl->parser.join();
    }
}

IngestResult LiveIngest::finish(const std::filesystem::path& run_dir) {
    auto& m = *m_impl;
    m.parser.join();
    auto options = ingest_options_for_run(run_dir);
    options.output = m.output;
    options.force = m.force;
    if (m.failure) {
        // The stored file gives the error its exact place (or, should the
        // stream have been misread, the right trace).
        m.again = true;
        m.writer.reset();
        m.reader.reset();
        return ingest_trace(options);
    }
    const auto types = emergency_types_of(options);
    const auto collisions = collisions_of(options);
    auto road = road_of(options);  // the committed run's network, as davn ingest RUN_DIR reads it
    auto r = complete(options, types, collisions, std::move(road), *m.reader, *m.writer, m.out);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m.start).count();
    return r;
}

bool LiveIngest::read_again() const noexcept { return m_impl->again; }

} // namespace davn::pipeline
