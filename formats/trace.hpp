// SPDX-License-Identifier: MIT
#pragma once

// Trace files, layout trace-v2 (schemas/trace-v2.json, schemas/trace-v2.md):
// the writer, fed batch by batch by the FCD reader, and the reader the
// replay streams records back from, which also reads trace-v1 (the same
// without the road). Nothing outside formats/ sees an HDF5 handle or an
// attribute name: a trace is a TraceInfo, its small tables, its road and
// its record columns.

#include "common/road.hpp"
#include "formats/run_record.hpp"
#include "ingest/collisions.hpp"
#include "ingest/fcd_reader.hpp"
#include "ingest/records.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace davn::formats {

// The layout the writer writes, and those the reader, the validator and
// the content hash take (newest first).
inline constexpr const char* trace_layout = "trace-v2";
inline constexpr std::string_view trace_layouts[] = {"trace-v2", "trace-v1"};
bool is_trace_layout(std::string_view version);

// Storage of the per-record columns (chunk length in elements; gzip level 0 =
// none). The defaults are what schemas/trace-v2.md explains. Every chunk
// carries a Fletcher32 checksum whatever the storage.
struct TraceStorage {
    std::uint64_t chunk = 1 << 17;
    int gzip_level = 0;
    bool shuffle = false;
};

// The files a trace was read from.
struct TraceSource {
    std::string fcd_file;           // file name, without folder
    std::string fcd_sha256;         // of the file's bytes (compressed bytes for .gz)
    std::uint64_t fcd_bytes = 0;
    std::uint64_t fcd_xml_bytes = 0;  // uncompressed XML
    std::string collisions_file;    // "" when none
    std::string collisions_sha256;
    std::string manifest_sha256;    // "" unless ingested from a run folder
    std::string sumo_version;       // from the FCD's header comment, "" when absent
};

// The root attributes of a trace.
struct TraceInfo {
    std::string schema_version;
    std::string davn_version, davn_commit;
    std::string content_hash;
    TraceSource source;
    double step_length = 0.0;  // s, NaN with fewer than two steps
    bool uniform_steps = true;
    double time_first = 0.0, time_last = 0.0;
    std::uint64_t step_count = 0, record_count = 0, vehicle_count = 0, lane_count = 0, collision_count = 0;
    bool truncated = false;
    std::vector<std::string> fcd_attributes;      // of: angle, type, pos, lane, acceleration, leader
    std::vector<std::string> ignored_attributes;
    std::vector<std::string> emergency_types;
    // The run that recorded the FCD (its manifest), for traces ingested from
    // a davn traffic run folder; empty for FCD recorded elsewhere.
    RunRecord traffic;

    bool has_leader() const;
    // The source files as "name sha256" lines (what datasets record).
    std::vector<std::string> source_lines() const;
};

// Calls f(name, info.member...) for every root attribute of a trace that
// every trace has, in the order they are written; the traffic_* attributes
// are the run record's (formats/run_record.hpp).
template <class F, class... I> void for_each_trace_attribute(F&& f, I&&... i) {
    f("schema_version", i.schema_version...);
    f("davn_version", i.davn_version...);
    f("davn_commit", i.davn_commit...);
    f("fcd_file", i.source.fcd_file...);
    f("fcd_sha256", i.source.fcd_sha256...);
    f("fcd_bytes", i.source.fcd_bytes...);
    f("fcd_xml_bytes", i.source.fcd_xml_bytes...);
    f("collisions_file", i.source.collisions_file...);
    f("collisions_sha256", i.source.collisions_sha256...);
    f("manifest_sha256", i.source.manifest_sha256...);
    f("sumo_version", i.source.sumo_version...);
    f("step_length", i.step_length...);
    f("uniform_steps", i.uniform_steps...);
    f("time_first", i.time_first...);
    f("time_last", i.time_last...);
    f("step_count", i.step_count...);
    f("record_count", i.record_count...);
    f("vehicle_count", i.vehicle_count...);
    f("lane_count", i.lane_count...);
    f("collision_count", i.collision_count...);
    f("truncated", i.truncated...);
    f("fcd_attributes", i.fcd_attributes...);
    f("ignored_attributes", i.ignored_attributes...);
    f("emergency_types", i.emergency_types...);
}

// Everything of a trace but its record columns: small, held whole.
struct TraceTables {
    std::vector<double> time;            // T
    std::vector<std::uint64_t> offset;   // T + 1: step t owns records offset[t] .. offset[t+1]-1
    std::vector<std::string> vehicle_id, vehicle_type;
    std::vector<std::uint8_t> vehicle_emergency;  // 0/1
    std::vector<std::string> lane_id;
    ingest::CollisionColumns collisions;
};

// The one table of a trace's datasets beside /records and /road: calls
// f(path, t.member...) for each, in the order they are written.
template <class F, class... T> void for_each_table_column(F&& f, T&&... t) {
    f("/steps/time", t.time...);
    f("/steps/offset", t.offset...);
    f("/vehicles/id", t.vehicle_id...);
    f("/vehicles/type", t.vehicle_type...);
    f("/vehicles/emergency", t.vehicle_emergency...);
    f("/lanes/id", t.lane_id...);
    f("/collisions/time", t.collisions.time...);
    f("/collisions/step", t.collisions.step...);
    f("/collisions/collider", t.collisions.collider...);
    f("/collisions/victim", t.collisions.victim...);
    f("/collisions/type", t.collisions.type...);
    f("/collisions/lane", t.collisions.lane...);
    f("/collisions/pos", t.collisions.pos...);
    f("/collisions/collider_speed", t.collisions.collider_speed...);
    f("/collisions/victim_speed", t.collisions.victim_speed...);
}

// The road as trace-v2 stores it (/road): the lanes' shapes concatenated,
// lane r owning points lane_offset[r] .. lane_offset[r+1]-1.
struct RoadColumns {
    std::vector<std::string> lane_id, lane_edge;
    std::vector<std::int32_t> lane_index;
    std::vector<double> lane_length;          // m
    std::vector<std::uint64_t> lane_offset;   // R + 1, the last entry P
    std::vector<double> x, y;                 // P, m
    std::vector<double> area;                 // x_min, y_min, x_max, y_max (m)
};

// The one table of /road: calls f(path, r.member...) for each dataset, in
// the order they are written. The area's source is /road/area's attribute
// road_area_source_attribute ("network" or "vehicles").
template <class F, class... R> void for_each_road_column(F&& f, R&&... r) {
    f("/road/lane_id", r.lane_id...);
    f("/road/lane_edge", r.lane_edge...);
    f("/road/lane_index", r.lane_index...);
    f("/road/lane_length", r.lane_length...);
    f("/road/lane_offset", r.lane_offset...);
    f("/road/x", r.x...);
    f("/road/y", r.y...);
    f("/road/area", r.area...);
}
inline constexpr const char* road_area_source_attribute = "source";

RoadColumns road_columns(const davn::Road& road);
const char* area_source_name(davn::Road::AreaSource source);  // "network", "vehicles"
// The road of `columns` and the area source named `source`; davn::Error
// "DATASET ..." naming the dataset that does not hold together (offsets
// that do not cover the points, a lane of fewer than two points, an area
// whose minimum lies above its maximum, an unknown source).
davn::Road road_of(const RoadColumns& columns, std::string_view source);

// Writes one trace-v2 file at `path` (normally AtomicOutput::temp_path()).
class TraceWriter final : public ingest::FcdHandler {
public:
    explicit TraceWriter(const std::filesystem::path& path, TraceStorage storage = {});
    ~TraceWriter() override;
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;

    void on_batch(ingest::FcdBatch& batch) override;  // takes the batch by swapping

    // What finish() records beside the records.
    struct Ending {
        ingest::CollisionColumns collisions;  // joined to the FCD (ingest::join_collisions)
        std::string collisions_file;          // its file name and sha256; "" when none
        std::string collisions_sha256;
        std::vector<std::string> emergency_types;
        std::string manifest_sha256;          // "" unless from a run folder
        RunRecord traffic;
        // The road of the network the FCD was recorded on (D31). None: no
        // lanes, and the area is the bounding box of every record's x and y
        // (all zero without records), area_source vehicles.
        std::optional<davn::Road> road;
    };
    // Writes the steps, vehicles, lanes, collisions and road, the root
    // attributes and the content hash, then closes the file. Returns the
    // content hash.
    std::string finish(const ingest::FcdReader& reader, Ending ending);
    // The road finish() wrote.
    const davn::Road& road() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// Records of a range of steps, in reused buffers: step first_step + i owns
// records offset[i] .. offset[i+1]-1. Columns not requested stay empty.
struct TraceRecords : ingest::RecordColumns {
    std::uint64_t first_step = 0;
    std::vector<std::uint64_t> offset;  // steps() + 1 entries, offset[0] = 0

    std::size_t steps() const noexcept { return offset.empty() ? 0 : offset.size() - 1; }
};

// Opens a trace for reading: the root attributes and small tables are read
// at once, records on demand. Opening proves the trace's content: the
// attributes and small tables, with the digests the writer stored for the
// record columns, must give the stored content hash; each record chunk read
// is checked by its Fletcher32 checksum.
class TraceReader {
public:
    // davn::Error when the file is not a trace of trace_layouts (saying what
    // it is), when its content does not match its content hash, or when its
    // road does not hold together.
    explicit TraceReader(const std::filesystem::path& path);
    ~TraceReader();
    TraceReader(TraceReader&&) noexcept;
    TraceReader& operator=(TraceReader&&) noexcept;

    const TraceInfo& info() const noexcept;
    const TraceTables& tables() const noexcept;
    // The road the trace carries (D31); nullopt for a trace-v1 file.
    std::optional<davn::Road> road() const;
    std::uint64_t step_count() const noexcept;
    std::uint64_t record_count() const noexcept;

    // Reads the records of steps [first, first + count) into `out`, reusing
    // its buffers (no allocation once they are large enough). Blocks of 64
    // to 1024 steps read the report's hour (8 columns, 2.7 M records) in
    // 0.05-0.1 s; see bench/bench-ingest.
    void read_steps(std::uint64_t first, std::uint64_t count, TraceRecords& out,
                    const ingest::RecordSelection& columns = ingest::all_record_columns()) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// A trace layout's tables as declarations, for check_table().
struct Table;
Table trace_table(std::string_view version = trace_layout);


} // namespace davn::formats
