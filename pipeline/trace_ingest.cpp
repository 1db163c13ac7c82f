// SPDX-License-Identifier: MIT
#include "pipeline/trace_ingest.hpp"

#include "common/files.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/sha256.hpp"
#include "ingest/collisions.hpp"
#include "traffic/manifest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

namespace davn::pipeline {

namespace fs = std::filesystem;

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
    TraceWriter writer(out.temp_path(), options.storage);
    reader.read(writer);
    TraceSources sources;
    sources.emergency_types = types;
    sources.manifest_sha256 = options.manifest_sha256;
    IngestResult r;
    r.content_hash = writer.finish(reader, collisions ? &*collisions : nullptr, sources);
    out.commit();
    r.summary = reader.summary();
    r.vehicles = reader.vehicle_ids().size();
    r.lanes = reader.lane_ids().size();
    r.collisions = collisions ? collisions->rows.size() : 0;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

} // namespace davn::pipeline
