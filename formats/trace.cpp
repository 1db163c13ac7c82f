// SPDX-License-Identifier: MIT
#include "formats/trace.hpp"

#include "common/error.hpp"
#include "common/handover.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "formats/column_writer.hpp"
#include "formats/detail.hpp"
#include "formats/h5.hpp"
#include "formats/hash.hpp"
#include "formats/layout.hpp"
#include "ingest/collisions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <pthread.h>
#include <thread>
#include <unordered_set>

namespace davn::formats {

namespace {

std::string record_path(const char* name) { return fmt::format("/records/{}", name); }

// Each layout the reader reads (the writer's first), its tables checked
// against it at the first use.
const Layout& trace_description(std::string_view version = trace_layout) {
    static const auto checked = [] {
        std::vector<const Layout*> out;
        for (const auto v : trace_layouts) out.push_back(&checked_layout(v, trace_table(v)));
        return out;
    }();
    for (const auto* l : checked) {
        if (l->version == version) return *l;
    }
    throw Error(fmt::format("'{}' is not a trace layout", version));
}

bool has_road(std::string_view version) { return version != "trace-v1"; }

template <class T> using ColumnWriter = detail::ColumnWriter<T>;

template <class T> using DatasetOf = h5::Dataset;

// A whole small table column.
template <class T> void write_whole(h5::Group& root, const DatasetSpec& spec, const std::vector<T>& v) {
    auto ds = create_described(root, spec, {v.size()}, {});
    if constexpr (std::is_same_v<T, std::string>) {
        ds.write_strings(v);
    } else if constexpr (std::is_same_v<T, std::uint8_t>) {
        spec.dtype == h5::Type::boolean ? ds.write_bools(v) : ds.write(std::span<const T>(v));
    } else {
        ds.write(std::span<const T>(v));
    }
}

template <class T> void read_whole(const h5::Group& root, const std::string& path, std::vector<T>& out) {
    const auto ds = root.open_dataset(path);
    if constexpr (std::is_same_v<T, std::string>) {
        out = ds.read_strings();
    } else {
        out = ds.read<T>();
    }
}

} // namespace

bool is_trace_layout(std::string_view version) {
    return std::find(std::begin(trace_layouts), std::end(trace_layouts), version) != std::end(trace_layouts);
}

bool TraceInfo::has_leader() const {
    return std::find(fcd_attributes.begin(), fcd_attributes.end(), "leader") != fcd_attributes.end();
}

std::vector<std::string> TraceInfo::source_lines() const {
    std::vector<std::string> out;
    out.push_back(fmt::format("{} {}", source.fcd_file, source.fcd_sha256));
    if (!source.collisions_file.empty()) {
        out.push_back(fmt::format("{} {}", source.collisions_file, source.collisions_sha256));
    }
    if (!source.manifest_sha256.empty()) {
        out.push_back(fmt::format("manifest.json {}", source.manifest_sha256));
    }
    return out;
}

Table trace_table(std::string_view version) {
    Table out;
    ingest::RecordColumns records;
    for_each_record_column(
        [&]<class T>(const char* name, const std::vector<T>&) {
            out.columns.push_back({record_path(name), column_type<T>()});
        },
        records);
    TraceTables tables;
    for_each_table_column(
        [&]<class T>(const char* path, const std::vector<T>&) { out.columns.push_back({path, column_type<T>()}); },
        tables);
    if (has_road(version)) {
        RoadColumns road;
        for_each_road_column(
            [&]<class T>(const char* path, const std::vector<T>&) { out.columns.push_back({path, column_type<T>()}); },
            road);
    }
    TraceInfo info;
    for_each_trace_attribute([&]<class T>(const char* name, const T&) { out.attributes.push_back({name, attribute_type<T>()}); },
                             info);
    out.attributes.push_back({content_hash_attribute, attribute_type<std::string>()});
    out.attributes.push_back({provenance_hash_attribute, attribute_type<std::string>()});
    detail::append_run_attributes(out, layout(version));
    return out;
}

// --- the road ----------------------------------------------------------------

const char* area_source_name(davn::Road::AreaSource source) {
    return source == davn::Road::AreaSource::network ? "network" : "vehicles";
}

RoadColumns road_columns(const davn::Road& road) {
    RoadColumns c;
    c.lane_offset.push_back(0);
    for (const auto& l : road.lanes) {
        c.lane_id.push_back(l.id);
        c.lane_edge.push_back(l.edge);
        c.lane_index.push_back(l.index);
        c.lane_length.push_back(l.length_m);
        c.x.insert(c.x.end(), l.x_m.begin(), l.x_m.end());
        c.y.insert(c.y.end(), l.y_m.begin(), l.y_m.end());
        c.lane_offset.push_back(c.x.size());
    }
    c.area = {road.area.x_min_m, road.area.y_min_m, road.area.x_max_m, road.area.y_max_m};
    return c;
}

davn::Road road_of(const RoadColumns& c, std::string_view source) {
    const auto lanes = c.lane_id.size();
    if (c.lane_edge.size() != lanes || c.lane_index.size() != lanes || c.lane_length.size() != lanes)
        throw Error(fmt::format("/road/lane_edge, /road/lane_index and /road/lane_length have {}, {} and {} entries "
                                "for {} lanes in /road/lane_id",
                                c.lane_edge.size(), c.lane_index.size(), c.lane_length.size(), lanes));
    if (c.lane_offset.size() != lanes + 1)
        throw Error(fmt::format("/road/lane_offset has {} entries for {} lanes", c.lane_offset.size(), lanes));
    if (c.y.size() != c.x.size())
        throw Error(fmt::format("/road/y has {} points, /road/x {}", c.y.size(), c.x.size()));
    if (c.lane_offset.front() != 0 || c.lane_offset.back() != c.x.size())
        throw Error(fmt::format("/road/lane_offset runs from {} to {}, not over the {} points of /road/x",
                                c.lane_offset.front(), c.lane_offset.back(), c.x.size()));
    if (c.area.size() != 4) throw Error(fmt::format("/road/area has {} entries, not 4", c.area.size()));
    davn::Road road;
    if (source == "network") road.area_source = davn::Road::AreaSource::network;
    else if (source == "vehicles") road.area_source = davn::Road::AreaSource::vehicles;
    else throw Error(fmt::format("/road/area@{} is \"{}\", not \"network\" or \"vehicles\"", road_area_source_attribute,
                                 source));
    road.area = {c.area[0], c.area[1], c.area[2], c.area[3]};
    if (!(road.area.x_min_m <= road.area.x_max_m) || !(road.area.y_min_m <= road.area.y_max_m))
        throw Error(fmt::format("/road/area [{}, {}, {}, {}] has a minimum above its maximum", c.area[0], c.area[1],
                                c.area[2], c.area[3]));
    for (std::size_t r = 0; r < lanes; ++r) {
        const auto first = c.lane_offset[r], end = c.lane_offset[r + 1];
        if (end < first || end - first < 2)
            throw Error(fmt::format("/road/lane_offset gives lane '{}' {}; a lane has at least 2 points", c.lane_id[r],
                                    end < first ? std::string("an end before its start")
                                                : fmt::format("{} point{}", end - first, end - first == 1 ? "" : "s")));
        RoadLane l;
        l.id = c.lane_id[r];
        l.edge = c.lane_edge[r];
        l.index = c.lane_index[r];
        l.length_m = c.lane_length[r];
        const auto a = static_cast<std::ptrdiff_t>(first), b = static_cast<std::ptrdiff_t>(end);
        l.x_m.assign(c.x.begin() + a, c.x.begin() + b);
        l.y_m.assign(c.y.begin() + a, c.y.begin() + b);
        road.lanes.push_back(std::move(l));
    }
    return road;
}

void detail::append_run_attributes(Table& table, const Layout& layout) {
    for (const auto& a : layout.attributes) {
        if (a.name.starts_with(run_attribute_prefix)) table.attributes.push_back({a.name, a.type, a.required});
    }
}

namespace {

const char* run_attribute_type(const RunAttribute::Value& v) {
    return std::visit([]<class T>(const T&) { return attribute_type<T>(); }, v);
}

} // namespace

void detail::write_run_record(h5::Object& root, const Layout& layout, const RunRecord& record) {
    for (const auto& a : record) {
        const auto it = std::find_if(layout.attributes.begin(), layout.attributes.end(),
                                     [&](const auto& d) { return d.name == a.name; });
        if (!a.name.starts_with(run_attribute_prefix) || it == layout.attributes.end() ||
            it->type != run_attribute_type(a.value)) {
            throw Error(fmt::format("cannot write @{} ({}) into a {} file: its layout does not describe it so",
                                    a.name, run_attribute_type(a.value), layout.version));
        }
        std::visit([&](const auto& v) { root.set_attr(a.name, v); }, a.value);
    }
}

RunRecord detail::read_run_record(const h5::Object& root, const Layout& layout) {
    RunRecord out;
    for (const auto& d : layout.attributes) {
        if (!d.name.starts_with(run_attribute_prefix) || !root.has_attr(d.name)) continue;
        RunAttribute a{d.name, {}};
        if (d.type == "float64") a.value = 0.0;
        else if (d.type == "int64") a.value = std::int64_t{0};
        else if (d.type == "uint64") a.value = std::uint64_t{0};
        else a.value = std::string();
        std::visit([&](auto& v) { root.read_attr(d.name, v); }, a.value);
        out.push_back(std::move(a));
    }
    return out;
}

// --- writing -----------------------------------------------------------------

struct TraceWriter::Impl {
    TraceStorage storage;
    h5::File file;
    ingest::RecordColumnsOf<ColumnWriter> records;
    std::vector<double> time;
    std::vector<std::uint64_t> offset{0};
    // The records' extent, the area of a trace without a network.
    double x_min = std::numeric_limits<double>::infinity(), x_max = -std::numeric_limits<double>::infinity();
    double y_min = std::numeric_limits<double>::infinity(), y_max = -std::numeric_limits<double>::infinity();
    davn::Road road;
    bool finished = false;

    // Appending and hashing run on a second thread, one batch behind the
    // parser: the batch is swapped with a spare one (no copy; the reader
    // refills the spare's old vectors). Only that thread touches HDF5 until
    // finish() joins it.
    std::thread worker;
    Handover<ingest::FcdBatch> full{2}, spare{2};
    std::exception_ptr failure;  // the worker's, once it has ended

    void append(const ingest::FcdBatch& b) {
        for_each_record_column([](const char*, auto& column, const auto& values) { column.add(values); }, records, b);
        time.insert(time.end(), b.time.begin(), b.time.end());
        for (const auto n : b.count) offset.push_back(offset.back() + n);
        for (const double v : b.x) {
            x_min = std::min(x_min, v);
            x_max = std::max(x_max, v);
        }
        for (const double v : b.y) {
            y_min = std::min(y_min, v);
            y_max = std::max(y_max, v);
        }
    }

    // The vehicles' extent as a road without lanes (all zero without records).
    davn::Road vehicles_road() const {
        davn::Road r;
        r.area_source = davn::Road::AreaSource::vehicles;
        if (x_min <= x_max && y_min <= y_max) r.area = {x_min, y_min, x_max, y_max};
        return r;
    }

    void run() {
        try {
            while (auto batch = full.pop()) {
                append(*batch);
                spare.push(std::move(*batch));
            }
        } catch (...) {
            failure = std::current_exception();
            full.fail(failure);
            spare.fail(failure);
        }
    }

    // Waits for the worker to drain and stop; rethrows its failure.
    void join() {
        if (worker.joinable()) {
            full.close();
            worker.join();
        }
        if (failure) std::rethrow_exception(failure);
    }
};

TraceWriter::TraceWriter(const std::filesystem::path& path, TraceStorage storage) : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    const auto& d = trace_description();
    m.storage = storage;
    m.file = h5::File::create(path);
    for (const auto& g : d.groups) m.file.root().create_group(g.substr(1));
    h5::DatasetOptions o;
    o.chunk = {storage.chunk};
    o.extensible = true;
    o.gzip_level = storage.gzip_level;
    o.shuffle = storage.shuffle;
    o.fletcher32 = true;
    for_each_record_column(
        [&](const char* name, auto& column) {
            column.open(create_described(m.file.root(), d.dataset(record_path(name)), {0}, o),
                        static_cast<std::size_t>(storage.chunk));
        },
        m.records);
    m.spare.push({});
    m.spare.push({});
    m.worker = std::thread([impl = m_impl.get()] {
        pthread_setname_np(pthread_self(), "davn-write");
        impl->run();
    });
}

TraceWriter::~TraceWriter() {
    try {
        m_impl->join();
    } catch (...) {
        // finish() surfaces errors; a writer dropped without it has failed already.
    }
}

void TraceWriter::on_batch(ingest::FcdBatch& b) {
    auto& m = *m_impl;
    auto slot = m.spare.pop();  // rethrows the worker's failure
    if (!slot) throw Error("cannot write the trace: its writer has stopped");
    std::swap(*slot, b);        // the reader gets the spare's old buffers back, capacity and all
    m.full.push(std::move(*slot));
}

std::string TraceWriter::finish(const ingest::FcdReader& reader, Ending ending) {
    auto& m = *m_impl;
    if (m.finished) throw Error("TraceWriter::finish called twice");
    m.finished = true;
    m.join();
    const auto& d = trace_description();
    const auto& sum = reader.summary();
    auto& root = m.file.root();

    std::map<std::string, std::string> known;
    for_each_record_column([&](const char* name, auto& column) { known[record_path(name)] = column.finish(); },
                           m.records);

    auto& emergency_types = ending.emergency_types;
    std::sort(emergency_types.begin(), emergency_types.end());
    emergency_types.erase(std::unique(emergency_types.begin(), emergency_types.end()), emergency_types.end());

    TraceTables t;
    t.time = std::move(m.time);
    t.offset = std::move(m.offset);
    t.vehicle_id = reader.vehicle_ids();
    t.vehicle_type = reader.vehicle_types();
    const std::unordered_set<std::string> etypes(emergency_types.begin(), emergency_types.end());
    for (const auto& type : t.vehicle_type) t.vehicle_emergency.push_back(etypes.count(type) ? 1 : 0);
    t.lane_id = reader.lane_ids();
    t.collisions = std::move(ending.collisions);
    // Small tables: written whole, contiguous.
    for_each_table_column([&](const char* path, const auto& values) { write_whole(root, d.dataset(path), values); },
                          t);
    m.road = ending.road ? std::move(*ending.road) : m.vehicles_road();
    for_each_road_column([&](const char* path, const auto& values) { write_whole(root, d.dataset(path), values); },
                         road_columns(m.road));
    root.open_dataset("/road/area").set_attr(road_area_source_attribute, area_source_name(m.road.area_source));

    TraceInfo info;
    info.schema_version = d.version;
    info.davn_version = version();
    info.davn_commit = git_commit();
    info.source = {sum.file_name,
                   sum.sha256,
                   sum.file_bytes,
                   sum.xml_bytes,
                   std::move(ending.collisions_file),
                   std::move(ending.collisions_sha256),
                   std::move(ending.manifest_sha256),
                   sum.sumo_version};
    info.step_length = sum.step_length;
    info.uniform_steps = sum.uniform_steps;
    info.time_first = sum.first_time;
    info.time_last = sum.last_time;
    info.step_count = t.time.size();
    info.record_count = t.offset.back();
    info.vehicle_count = t.vehicle_id.size();
    info.lane_count = t.lane_id.size();
    info.collision_count = t.collisions.size();
    info.truncated = sum.truncated;
    info.fcd_attributes = ingest::attribute_names(sum.present);
    info.ignored_attributes = sum.ignored_attributes;
    info.emergency_types = std::move(emergency_types);
    for_each_trace_attribute([&](const char* name, const auto& value) { root.set_attr(name, value); }, info);
    detail::write_run_record(root, d, ending.traffic);

    const auto hash = store_hashes(m.file, d, known);
    m.file.close();
    return hash;
}

const davn::Road& TraceWriter::road() const noexcept { return m_impl->road; }

// --- reading -----------------------------------------------------------------

struct TraceReader::Impl {
    h5::File file;
    TraceInfo info;
    TraceTables tables;
    std::optional<davn::Road> road;
    ingest::RecordColumnsOf<DatasetOf> records;
};

TraceReader::TraceReader(const std::filesystem::path& path) : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    trace_description();
    m.file = open_layout(path, trace_layouts);
    const auto& root = m.file.root();
    for_each_trace_attribute([&](const char* name, auto& value) { root.read_attr(name, value); }, m.info);
    root.read_attr(content_hash_attribute, m.info.content_hash);
    const auto& d = trace_description(m.info.schema_version);
    m.info.traffic = detail::read_run_record(root, d);
    for_each_table_column([&](const char* p, auto& values) { read_whole(root, p, values); }, m.tables);
    RoadColumns road;
    if (has_road(d.version)) {
        for_each_road_column([&](const char* p, auto& values) { read_whole(root, p, values); }, road);
    }
    for_each_record_column([&](const char* name, h5::Dataset& ds) { ds = root.open_dataset(record_path(name)); },
                           m.records);
    verify_hashes(m.file);
    const auto& t = m.tables;
    if (t.offset.size() != t.time.size() + 1)
        throw Error(fmt::format("cannot read '{}': /steps/offset has {} entries for {} steps", path.string(),
                                t.offset.size(), t.time.size()));
    const auto records = t.offset.back();
    for_each_record_column(
        [&](const char* name, const h5::Dataset& ds) {
            if (ds.size() != records)
                throw Error(fmt::format("cannot read '{}': {} has {} rows, /steps/offset ends at {}", path.string(),
                                        record_path(name), ds.size(), records));
        },
        m.records);
    if (has_road(d.version)) {
        try {
            m.road = road_of(road, root.open_dataset("/road/area").attr_string(road_area_source_attribute));
        } catch (const Error& e) {
            throw Error(fmt::format("cannot read '{}': {}", path.string(), e.what()));
        }
    }
}

TraceReader::~TraceReader() = default;
TraceReader::TraceReader(TraceReader&&) noexcept = default;
TraceReader& TraceReader::operator=(TraceReader&&) noexcept = default;

const TraceInfo& TraceReader::info() const noexcept { return m_impl->info; }
const TraceTables& TraceReader::tables() const noexcept { return m_impl->tables; }
std::optional<davn::Road> TraceReader::road() const { return m_impl->road; }
std::uint64_t TraceReader::step_count() const noexcept { return m_impl->tables.time.size(); }
std::uint64_t TraceReader::record_count() const noexcept { return m_impl->tables.offset.back(); }

void TraceReader::read_steps(std::uint64_t first, std::uint64_t count, TraceRecords& out,
                             const ingest::RecordSelection& columns) const {
    const auto& m = *m_impl;
    const auto& offset = m.tables.offset;
    const std::uint64_t steps = m.tables.time.size();
    if (first > steps || count > steps - first)
        throw Error(fmt::format("cannot read steps {}..{} of a trace with {} steps", first, first + count, steps));
    out.first_step = first;
    const std::uint64_t r0 = offset[first];
    const std::uint64_t r1 = offset[first + count];
    out.offset.resize(static_cast<std::size_t>(count + 1));
    for (std::uint64_t i = 0; i <= count; ++i) out.offset[i] = offset[first + i] - r0;
    const auto n = r1 - r0;
    for_each_record_column(
        [&](const char*, bool wanted, const h5::Dataset& ds, auto& buf) {
            if (wanted && n > 0) ds.read_rows(r0, n, buf);
            else buf.clear();
        },
        columns, m.records, out);
}

} // namespace davn::formats
