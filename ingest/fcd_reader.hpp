// SPDX-License-Identifier: MIT
#pragma once

#include "ingest/records.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace davn::ingest {

class ByteSource;

// One batch of complete timesteps as columns. The reader refills the same
// object for every batch (the vectors keep their capacity).
struct FcdBatch : RecordColumns {
    // Per step of this batch; its records follow in file order within each step.
    std::vector<double> time;
    std::vector<std::uint32_t> count;  // records of each step

    std::size_t steps() const noexcept { return time.size(); }
    void clear() noexcept;
};

// Receives the batches, in file order. A handler may keep a batch's memory
// by swapping it with an FcdBatch of its own (no copy); the reader clears
// whatever it gets back before refilling it.
class FcdHandler {
public:
    virtual ~FcdHandler() = default;
    virtual void on_batch(FcdBatch& batch) = 0;
};

struct FcdOptions {
    bool allow_truncated = false;           // keep the complete timesteps of a cut file
    std::size_t chunk_bytes = 512 << 10;    // XML parsed per chunk (grows for a bigger timestep);
                                            // small enough to stay in cache while parsed
    bool prefetch = true;                   // read/decompress/hash on a second thread
    unsigned threads = 0;                   // chunks parsed on this many workers, merged in order
                                            // (0: one per core; 1: none, on the calling thread)
    bool dom = false;                       // parse every chunk with pugixml's DOM, never the scan
                                            // of SUMO's plain layout (tests: both give the same)
};

// Optional per-record attributes, as bits of FcdSummary::present.
enum FcdAttribute : unsigned {
    attr_angle = 1u << 0,
    attr_type = 1u << 1,
    attr_pos = 1u << 2,
    attr_lane = 1u << 3,
    attr_acceleration = 1u << 4,
    attr_leader = 1u << 5,  // leaderID, leaderGap, leaderSpeed
};

// The vehicle attributes the reader keeps (besides the id), as SUMO's
// --fcd-output.attributes takes them: davn traffic asks SUMO for these and
// no others, so it spends no time formatting what no column stores.
inline constexpr const char* fcd_vehicle_attributes =
    "x,y,angle,type,speed,pos,lane,acceleration,leaderID,leaderSpeed,leaderGap";

struct FcdSummary {
    std::string file_name;        // without folder
    std::string sha256;           // of the file's bytes (compressed for .gz)
    std::uint64_t file_bytes = 0;
    std::uint64_t xml_bytes = 0;  // uncompressed
    bool gzip = false;
    std::string sumo_version;     // from the header comment, "" when absent
    std::uint64_t steps = 0;
    std::uint64_t records = 0;
    double first_time = 0.0, last_time = 0.0;
    double step_length = 0.0;     // first step difference; NaN with fewer than 2 steps
    bool uniform_steps = true;    // every difference equals step_length (to 1e-9 s)
    bool truncated = false;
    unsigned present = 0;         // FcdAttribute bits seen in at least one record
    std::vector<std::string> ignored_attributes;  // sorted, once each
    std::vector<std::string> ignored_elements;
};

// Names of the optional attributes in `present` ("angle", "type", ...).
std::vector<std::string> attribute_names(unsigned present);

// Streams an FCD file (.xml or .xml.gz, detected by magic bytes): cuts the
// XML at timestep boundaries, parses each chunk into reused memory (SUMO's
// plain layout by a scan, anything else by pugixml's DOM) and hands out
// timestep-aligned column batches. Vehicles and lanes
// are numbered in order of first appearance. Bad input throws davn::Error
// naming file:line:column.
class FcdReader {
public:
    explicit FcdReader(std::filesystem::path path, FcdOptions options = {});
    // Reads `source`, the bytes of the file at `path` (which names it in the
    // summary and in messages) as they arrive.
    FcdReader(std::filesystem::path path, std::shared_ptr<ByteSource> source, FcdOptions options = {});
    // Reads a whole FCD document held in memory (tests, the fuzzer); places
    // in messages are named "<memory>:line:column".
    struct Text {
        std::string_view text;
    };
    explicit FcdReader(Text text, FcdOptions options = {});
    ~FcdReader();
    FcdReader(const FcdReader&) = delete;
    FcdReader& operator=(const FcdReader&) = delete;

    // Reads the whole file; once.
    void read(FcdHandler& handler);

    const FcdSummary& summary() const noexcept;
    const std::vector<std::string>& vehicle_ids() const noexcept;
    // Base type of each vehicle (before any '@' of a bluelight rename), as
    // first seen; "" for a vehicle seen only as a leader or without type.
    const std::vector<std::string>& vehicle_types() const noexcept;
    const std::vector<std::string>& lane_ids() const noexcept;
    // The time of each step handed out, in order.
    const std::vector<double>& step_times() const noexcept;
    // Index of a vehicle id, -1 when the FCD never named it.
    std::int32_t find_vehicle(std::string_view id) const;

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

} // namespace davn::ingest
