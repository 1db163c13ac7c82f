// SPDX-License-Identifier: MIT
#pragma once

// Trace files (schemas/trace-v1.json): the writer, fed batch by batch by the
// FCD reader, and the reader the replay uses to stream records back.

#include "ingest/fcd_reader.hpp"
#include "pipeline/h5.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace davn::ingest {
struct CollisionLog;
}

namespace davn::pipeline {

inline constexpr const char* trace_schema_version = "trace-v1";

// Storage of the per-record columns (chunk length in elements; gzip level 0 =
// none). The defaults are what schemas/trace-v1.md explains.
struct TraceStorage {
    std::uint64_t chunk = 1 << 17;
    int gzip_level = 0;
    bool shuffle = false;
};

// Where the trace came from, beyond what the reader itself knows.
struct TraceSources {
    std::vector<std::string> emergency_types;  // base type names
    std::string manifest_sha256;               // "" unless ingested from a run folder
};

// Writes one trace file at `path` (normally AtomicOutput::temp_path()).
class TraceWriter final : public ingest::FcdHandler {
public:
    explicit TraceWriter(const std::filesystem::path& path, TraceStorage storage = {});
    ~TraceWriter() override;
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;

    void on_batch(ingest::FcdBatch& batch) override;  // takes the batch by swapping

    // Writes the steps, vehicles, lanes and collisions (collider and victim
    // must be vehicles of the FCD: davn::Error naming the collision's place
    // otherwise), the root attributes and the content hash, then closes the
    // file. Returns the content hash.
    std::string finish(const ingest::FcdReader& reader, const ingest::CollisionLog* collisions,
                       const TraceSources& sources);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// Record columns a TraceReader can read, as bits.
enum TraceColumn : unsigned {
    col_vehicle = 1u << 0,
    col_x = 1u << 1,
    col_y = 1u << 2,
    col_speed = 1u << 3,
    col_lane = 1u << 4,
    col_leader = 1u << 5,
    col_leader_gap = 1u << 6,
    col_leader_speed = 1u << 7,
    col_angle = 1u << 8,
    col_pos = 1u << 9,
    col_acceleration = 1u << 10,
    // What the replay needs per step.
    replay_columns = col_vehicle | col_x | col_y | col_speed | col_lane | col_leader | col_leader_gap |
                     col_leader_speed,
    all_columns = (1u << 11) - 1,
};

// Records of a range of steps, in reused buffers: step first_step + i owns
// records offset[i] .. offset[i+1]-1. Columns not requested stay empty.
struct TraceRecords {
    std::uint64_t first_step = 0;
    std::vector<std::uint64_t> offset;  // steps() + 1 entries, offset[0] = 0
    std::vector<std::int32_t> vehicle, lane, leader;
    std::vector<double> x, y, speed, leader_gap, leader_speed, angle, pos, acceleration;

    std::size_t steps() const noexcept { return offset.empty() ? 0 : offset.size() - 1; }
    std::size_t records() const noexcept { return offset.empty() ? 0 : static_cast<std::size_t>(offset.back()); }
};

struct TraceCollisions {
    std::vector<double> time;
    std::vector<std::int32_t> step;  // index into the steps, -1 when no step has that time
    std::vector<std::int32_t> collider, victim;  // vehicle indices
    std::vector<std::string> type, lane;
    std::vector<double> pos, collider_speed, victim_speed;

    std::size_t size() const noexcept { return time.size(); }
};

// Opens a trace for reading. The small tables (steps, vehicles, lanes,
// collisions) are read at once; records are read on demand.
class TraceReader {
public:
    explicit TraceReader(const std::filesystem::path& path);  // davn::Error if not a trace-v1 file
    ~TraceReader();
    TraceReader(TraceReader&&) noexcept;
    TraceReader& operator=(TraceReader&&) noexcept;

    std::uint64_t step_count() const noexcept;
    std::uint64_t record_count() const noexcept;
    double step_length() const;        // root attribute step_length
    std::string content_hash() const;  // root attribute content_hash
    bool truncated() const;

    std::span<const double> times() const noexcept;          // T
    std::span<const std::uint64_t> offsets() const noexcept;  // T + 1

    const std::vector<std::string>& vehicle_ids() const noexcept;
    const std::vector<std::string>& vehicle_types() const noexcept;
    std::span<const std::uint8_t> emergency() const noexcept;  // 0/1 per vehicle
    const std::vector<std::string>& lane_ids() const noexcept;
    const TraceCollisions& collisions() const noexcept;

    // Reads the records of steps [first, first + count) into `out`, reusing
    // its buffers (no allocation once they are large enough). Blocks of 64
    // to 1024 steps read the report's hour (8 columns, 2.7 M records) in
    // 0.05-0.1 s; see bench/bench-ingest.
    void read_steps(std::uint64_t first, std::uint64_t count, TraceRecords& out,
                    unsigned columns = replay_columns) const;

    const h5::File& file() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace davn::pipeline
