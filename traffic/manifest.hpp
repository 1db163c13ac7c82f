// SPDX-License-Identifier: MIT
#pragma once

// A run folder's manifest.json, format davn-traffic-run/3 (docs/TRAFFIC.md):
// the record of one traffic run. Written by run_traffic, read by ingest.

#include "traffic/run.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace davn::traffic {

// v2: SUMO ran with its clock frozen ("clock"); no wall time, so the same
// job gives the same manifest. v3: davn compressed the FCD
// ("fcd_compression"). v4: any scenario ("scenario" has its name, network
// kind, netconvert arguments, emergency types and replay defaults; the
// network is network.net.xml; "recording" has the positions' extent).
// Readers take every version; runs before v4 are of the ring.
inline constexpr const char* manifest_format = "davn-traffic-run/4";
inline constexpr const char* manifest_format_v3 = "davn-traffic-run/3";
inline constexpr const char* manifest_format_v2 = "davn-traffic-run/2";
inline constexpr const char* manifest_format_v1 = "davn-traffic-run/1";

// What the run check found in the FCD (when it got that far).
struct Recording {
    std::uint64_t timesteps = 0;
    std::optional<std::int64_t> first_time_ms, last_time_ms;
    std::uint64_t records = 0;
    std::uint64_t fcd_decompressed_bytes = 0;
    double radius_min_m = 0.0, radius_max_m = 0.0;
    Area extent;
};

struct Manifest {
    std::string format = manifest_format;
    std::string status = "running";  // "ok" or "failed" once written
    std::string failure;             // why, when failed
    std::string davn_version, davn_commit;
    std::string job;                 // job_key(inputs)
    RunInputs inputs;
    std::string sumo_program, netconvert_version, netconvert_program;
    int sumo_exit_status = -1;       // 128 + signal when killed, -1 when never run
    std::vector<std::string> command_line;
    VehicleCounts vehicles;          // davn's demand (density, rate); all 0 for a scenario's own routes
    std::string network;             // the scenario's network kind: "net", "plain", "osm"
    std::vector<std::string> netconvert_args;
    std::vector<std::string> emergency_types;  // scenario.toml's, beside vClass="emergency"
    std::optional<Recording> recording;
    std::uint64_t collision_records = 0;
    std::string clock;               // SUMO's frozen clock; empty in v1 manifests
    std::optional<Compression> fcd_compression;  // absent before v3 (SUMO's own zlib)
    std::map<std::string, std::string> files;  // path in the folder -> sha256, the manifest excepted
};

// The manifest as JSON text (keys sorted, two-space indent, final newline).
std::string manifest_text(const Manifest& m);

// Reads RUN_DIR/manifest.json; refuses (davn::Error) a run folder whose
// manifest is missing, unreadable, of another format or not status "ok".
Manifest read_manifest(const std::filesystem::path& run_dir);

// The replay defaults of davn's ring scenario: those of a run whose
// manifest predates scenarios.
std::string ring_replay_defaults();

} // namespace davn::traffic
