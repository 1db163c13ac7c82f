// SPDX-License-Identifier: MIT
#pragma once

// One SUMO run of a scenario for one set of parameters (a density, scale or
// rate, and a seed), recorded in a run folder with its manifest
// (docs/TRAFFIC.md, docs/SCENARIOS.md).
//
// traffic/ starts SUMO and records the run; reading SUMO's XML is ingest's.
// A run reaches what it reads through RunReader, which pipeline/ gives it
// (pipeline/traffic.hpp).

#include "common/road.hpp"
#include "traffic/parameters.hpp"
#include "traffic/routes.hpp"
#include "traffic/scenario.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace davn::traffic {

// How fcd.xml.gz is compressed (the manifest's "fcd_compression").
struct Compression {
    std::string library;  // "libdeflate 1.14"
    int level = 0;
    std::uint64_t member_bytes = 0;
};

// What the run check and the manifest need of the FCD SUMO wrote.
struct FcdRecord {
    std::vector<std::int64_t> times_ms;   // each timestep
    std::vector<std::uint32_t> vehicles;  // records in that timestep
    bool closed = false;                  // </fcd-export> seen
    std::uint64_t records = 0;
    std::uint64_t xml_bytes = 0;
    double radius_min_m = 0.0, radius_max_m = 0.0;  // of hypot(x, y) over all records
    Area extent;                          // of x, y over all records
    std::string sha256;                   // of fcd.xml.gz, once written
    std::optional<std::string> failure;   // the bytes could not be read, scanned or stored
};

// SUMO's FCD on its way into the run folder, from a FIFO that SUMO writes.
// The destructor of a sink that was not finished stops it and removes the
// FIFO.
class FcdSink {
public:
    virtual ~FcdSink() = default;
    virtual Compression compression() const = 0;
    // Once SUMO has ended: what it wrote.
    virtual FcdRecord finish() = 0;
};

// What a run reads and rewrites of SUMO's files.
class RunReader {
public:
    virtual ~RunReader() = default;
    // SUMO's --fcd-output.attributes: what the FCD must hold.
    virtual std::string fcd_attributes() const = 0;
    // The network's road (D31): its non-internal lanes and area.
    virtual Road road(const std::filesystem::path& net) = 0;
    // Copies the SUMO routes file `in` to `out` with the type of its i-th
    // <trip> or <vehicle> set to types(n)[i], n being how many it holds;
    // returns n.
    // The first edge a route of the routes file `file` names that is not in
    // `edges`, as a message naming the file and place; nothing when all are.
    virtual std::optional<std::string> unknown_route_edge(const std::filesystem::path& file,
                                                          const std::set<std::string>& edges) = 0;
    virtual std::size_t set_types(const std::filesystem::path& in, const std::filesystem::path& out,
                                  const std::function<std::vector<std::string>(std::size_t n)>& types) = 0;
    // Makes `fifo` a FIFO and stores what SUMO writes into it as `file`.
    virtual std::unique_ptr<FcdSink> open_fcd(const std::filesystem::path& fifo,
                                              const std::filesystem::path& file) = 0;
    // The <collision> records of SUMO's collision output; davn::Error when
    // it is not a complete one.
    virtual std::uint64_t count_collisions(const std::filesystem::path& file) = 0;
};

struct RunOptions {
    Parameters parameters;
    std::filesystem::path run_dir;
    // The scenario, read (load_scenario) by whoever checked the parameters
    // against its demand kind; empty: davn's ring.
    std::optional<Scenario> scenario;
    // A planned job's SUMO and scenario: a run on a machine with others
    // fails (davn::Error) before it starts. Empty: not checked.
    std::string expect_sumo_version;
    std::string expect_scenario_sha256;
    bool force = false;                     // replace an existing run_dir
    std::vector<std::string> command_line;  // recorded in the manifest as given
    bool show_progress = true;
};

struct RunResult {
    bool ok = false;
    std::filesystem::path run_dir;      // RUN_DIR, or RUN_DIR.failed
    std::string failure;                // why the run failed (empty when ok)
    std::vector<std::string> log_tail;  // SUMO's last log lines, on failure
    VehicleCounts counts;
    std::uint64_t collisions = 0;       // <collision> records in collisions.xml
    double wall_time_s = 0.0;
    std::chrono::steady_clock::time_point sumo_ended;  // when SUMO was reaped
};

// The names of the FCD in a run folder: the FIFO SUMO is configured to
// write, and the file davn stores it as.
inline constexpr const char* fcd_fifo_name = "fcd.xml";
inline constexpr const char* fcd_file_name = "fcd.xml.gz";
// The network SUMO drives on, in the run folder; run folders made before
// scenarios hold the ring's as legacy_network_file_name.
inline constexpr const char* network_file_name = "network.net.xml";
inline constexpr const char* legacy_network_file_name = "ring.net.xml";

// Runs SUMO in a temporary sibling folder and renames it to run_dir when
// SUMO exited 0 and the FCD is complete (closed, last timestep = last step
// of the duration, every timestep holding every vehicle, every position on
// the ring); otherwise keeps it as RUN_DIR.failed with status "failed".
// SUMO writes the FCD into a FIFO, which `reader` stores and checks as it
// passes. Throws davn::UsageError for bad options or an existing run_dir
// without force, davn::Error when SUMO or netconvert cannot be found.
RunResult run_traffic(const RunOptions& options, RunReader& reader);

} // namespace davn::traffic
