// SPDX-License-Identifier: MIT
#pragma once

// `davn ingest`: one FCD (and its collision output) into one trace file.

#include "ingest/fcd_reader.hpp"
#include "pipeline/trace_file.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace davn::pipeline {

struct IngestOptions {
    std::filesystem::path fcd;
    std::filesystem::path collisions;                  // empty: none
    std::vector<std::string> emergency_types;          // base type names
    std::vector<std::filesystem::path> type_files;     // SUMO route/additional files: vClass="emergency" types
    std::filesystem::path output;
    bool allow_truncated = false;
    bool force = false;
    std::string manifest_sha256;
    TraceStorage storage;
    std::size_t chunk_bytes = 512 << 10;  // XML per parsed chunk
};

struct IngestResult {
    ingest::FcdSummary summary;
    std::string content_hash;
    std::uint64_t vehicles = 0, lanes = 0, collisions = 0;
    double seconds = 0.0;
};

// The options for a run folder written by `davn traffic`: refuses a run
// whose manifest does not say status "ok"; takes fcd.xml.gz (or fcd.xml),
// collisions.xml and the emergency types of its route and type files.
IngestOptions ingest_options_for_run(const std::filesystem::path& run_dir);

// Streams the FCD into a trace at options.output, written under a temporary
// name and renamed into place only when complete.
IngestResult ingest_trace(const IngestOptions& options);

} // namespace davn::pipeline
