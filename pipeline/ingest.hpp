// SPDX-License-Identifier: MIT
#pragma once

// `davn ingest`: one FCD (and its collision output) into one trace file.

#include "ingest/fcd_reader.hpp"
#include "formats/trace.hpp"
#include "traffic/run.hpp"

#include <optional>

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
    std::string manifest_sha256;                       // "" unless from a run folder
    std::optional<traffic::RunInputs> traffic;         // the run's inputs, from its manifest
    formats::TraceStorage storage;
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
// collisions.xml, the emergency types of its route and type files, and the
// run's inputs (recorded in the trace).
IngestOptions ingest_options_for_run(const std::filesystem::path& run_dir);

// Streams the FCD into a trace at options.output, written under a temporary
// name and renamed into place only when complete. Without emergency types
// it warns that blocking times will be 0, naming the FCD's vehicle types.
IngestResult ingest_trace(const IngestOptions& options);

} // namespace davn::pipeline
