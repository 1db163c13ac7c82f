// SPDX-License-Identifier: MIT
#pragma once

// `davn ingest`: one FCD (and its collision output) into one trace file.

#include "ingest/fcd_reader.hpp"
#include "formats/trace.hpp"
#include "traffic/parameters.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace davn::ingest {
class ByteQueue;
}

namespace davn::pipeline {

struct IngestOptions {
    std::filesystem::path fcd;
    std::filesystem::path collisions;                  // empty: none
    // The SUMO network the FCD was recorded on: the trace's road (D31).
    // Empty: no lanes, the area the vehicles' extent.
    std::filesystem::path net;
    std::vector<std::string> emergency_types;          // base type names
    std::vector<std::filesystem::path> type_files;     // SUMO route/additional files: vClass="emergency" types
    std::filesystem::path output;
    bool allow_truncated = false;
    bool force = false;
    std::string manifest_sha256;                       // "" unless from a run folder
    std::optional<traffic::RunInputs> traffic;         // the run's inputs, from its manifest
    formats::TraceStorage storage;
    std::size_t chunk_bytes = 512 << 10;  // XML per parsed chunk
    unsigned threads = 0;                 // parsing workers (FcdOptions::threads); the trace is the same
};

struct IngestResult {
    ingest::FcdSummary summary;
    std::string content_hash;
    std::uint64_t vehicles = 0, lanes = 0, collisions = 0;
    double seconds = 0.0;
};

// The options for a run folder written by `davn traffic`: refuses a run
// whose manifest does not say status "ok"; takes fcd.xml.gz (or fcd.xml),
// collisions.xml, the network (traffic::network_file_name, or
// legacy_network_file_name in a folder made before; none when neither is
// there), the emergency types of its route and type files, and the run's
// inputs (recorded in the trace).
IngestOptions ingest_options_for_run(const std::filesystem::path& run_dir);

// Streams the FCD into a trace at options.output, written under a temporary
// name and renamed into place only when complete; the network, like the
// collisions, is read first. Warns without emergency types that blocking
// times will be 0, naming the FCD's vehicle types; without leader
// attributes that risky and blocking times will be NaN; and without a
// network that the trace's area is the vehicles' extent.
IngestResult ingest_trace(const IngestOptions& options);

// A trace made while its run is recorded (davn traffic --trace): the FCD is
// parsed as its bytes arrive in `fcd`, on a thread of its own. finish()
// completes it with the committed run folder's options, so the trace is the
// one `davn ingest RUN_DIR` makes.
class LiveIngest {
public:
    // `fcd_path` is where the FCD's bytes are stored (its name goes into
    // the trace). Refuses an existing output without force before anything
    // runs.
    LiveIngest(std::filesystem::path output, bool force, std::filesystem::path fcd_path,
               std::shared_ptr<ingest::ByteQueue> fcd);
    ~LiveIngest();  // an unfinished trace is removed
    LiveIngest(const LiveIngest&) = delete;
    LiveIngest& operator=(const LiveIngest&) = delete;

    // Waits for the parse to end, then completes and commits the trace for
    // the run folder `run_dir`. When the parse failed, ingests the stored
    // file instead, whose errors name their place exactly.
    IngestResult finish(const std::filesystem::path& run_dir);
    // Whether finish() had to read the stored file.
    bool read_again() const noexcept;

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

} // namespace davn::pipeline
