// SPDX-License-Identifier: MIT
#include "pipeline/ingest.hpp"

#include "common/files.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/sha256.hpp"
#include "ingest/collisions.hpp"
#include "traffic/manifest.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <iterator>
#include <set>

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
    // Emergency vehicles are those whose vType has vClass="emergency", in
    // the route and type files the manifest lists.
    for (const auto& [name, digest] : manifest.files)
        if (name.ends_with(".rou.xml") || name.ends_with(".add.xml")) o.type_files.push_back(run_dir / name);
    o.manifest_sha256 = sha256_file(run_dir / "manifest.json");
    o.traffic = manifest.inputs;
    return o;
}

IngestResult ingest_trace(const IngestOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    auto types = options.emergency_types;
    for (const auto& t : ingest::emergency_types(options.type_files))
        if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);

    // Collisions first: a bad collision file fails before the long part.
    std::optional<ingest::CollisionLog> collisions;
    if (!options.collisions.empty()) collisions = ingest::read_collisions(options.collisions);

    AtomicOutput out(options.output, options.force);
    ingest::FcdOptions fo;
    fo.allow_truncated = options.allow_truncated;
    fo.chunk_bytes = options.chunk_bytes;
    ingest::FcdReader reader(options.fcd, fo);
    formats::TraceWriter writer(out.temp_path(), options.storage);
    reader.read(writer);
    IngestResult r;
    r.content_hash = writer.finish(reader, collisions ? &*collisions : nullptr, types, options.manifest_sha256,
                                   options.traffic);
    out.commit();
    if (types.empty()) {
        warn_no_emergency_types(reader);
    }
    r.summary = reader.summary();
    r.vehicles = reader.vehicle_ids().size();
    r.lanes = reader.lane_ids().size();
    r.collisions = collisions ? collisions->rows.size() : 0;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

} // namespace davn::pipeline
