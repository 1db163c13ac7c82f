// SPDX-License-Identifier: MIT
#include "pipeline/trace_file.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "ingest/collisions.hpp"
#include "pipeline/schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <unordered_set>

namespace davn::pipeline {

namespace {

// One extensible column: values are gathered into whole chunks before they
// reach HDF5 (no partial-chunk rewrites), and hashed on the way so the
// content hash need not read them back.
template <typename T> class Column {
public:
    // Opened in place: a moved-over Sha256 would leak its context.
    void open(h5::Dataset ds, std::size_t chunk) {
        m_ds = std::move(ds);
        m_chunk = chunk;
        m_buf.reserve(chunk);
    }

    void add(std::span<const T> v) {
        if (v.empty()) return;
        m_sha.update(std::as_bytes(v));
        std::size_t i = 0;
        while (i < v.size()) {
            const auto k = std::min(m_chunk - m_buf.size(), v.size() - i);
            m_buf.insert(m_buf.end(), v.begin() + static_cast<std::ptrdiff_t>(i),
                         v.begin() + static_cast<std::ptrdiff_t>(i + k));
            i += k;
            if (m_buf.size() == m_chunk) {
                m_ds.append(std::span<const T>(m_buf));
                m_buf.clear();
            }
        }
    }

    // Flushes the last partial chunk; returns the sha256 of all values.
    std::string finish() {
        if (!m_buf.empty()) m_ds.append(std::span<const T>(m_buf));
        m_buf.clear();
        return m_sha.hex_digest();
    }

private:
    h5::Dataset m_ds;
    std::size_t m_chunk = 0;
    std::vector<T> m_buf;
    Sha256 m_sha;
};

const Schema& trace_schema() { return schema(trace_schema_version); }

} // namespace

struct TraceWriter::Impl {
    std::filesystem::path path;
    TraceStorage storage;
    h5::File file;
    Column<std::int32_t> vehicle, lane, leader;
    Column<double> x, y, speed, angle, pos, acceleration, leader_gap, leader_speed;
    std::vector<double> time;
    std::vector<std::uint64_t> offset{0};
    bool finished = false;

    // Appending and hashing run on a second thread, one batch behind the
    // parser: the batch is swapped into one of two slots (no copy; the
    // reader refills the slot's old vectors). Only that thread touches HDF5 until finish() joins it.
    std::thread worker;
    std::mutex mutex;
    std::condition_variable cv;
    ingest::FcdBatch slot[2];
    bool full[2] = {false, false};
    int next_in = 0, next_out = 0;
    bool closing = false;
    std::exception_ptr failure;

    void append(const ingest::FcdBatch& b) {
        vehicle.add(b.vehicle);
        x.add(b.x);
        y.add(b.y);
        speed.add(b.speed);
        angle.add(b.angle);
        pos.add(b.pos);
        acceleration.add(b.acceleration);
        lane.add(b.lane);
        leader.add(b.leader);
        leader_gap.add(b.leader_gap);
        leader_speed.add(b.leader_speed);
        time.insert(time.end(), b.time.begin(), b.time.end());
        for (const auto n : b.count) offset.push_back(offset.back() + n);
    }

    void run() {
        for (;;) {
            {
                std::unique_lock lock(mutex);
                cv.wait(lock, [&] { return full[next_out] || closing; });
                if (!full[next_out]) return;  // closing and drained
            }
            try {
                append(slot[next_out]);
            } catch (...) {
                std::lock_guard lock(mutex);
                failure = std::current_exception();
                full[next_out] = false;
                cv.notify_all();
                return;
            }
            {
                std::lock_guard lock(mutex);
                full[next_out] = false;
                next_out ^= 1;
            }
            cv.notify_all();
        }
    }

    // Waits for the worker to drain and stop; rethrows its failure.
    void join() {
        if (worker.joinable()) {
            {
                std::lock_guard lock(mutex);
                closing = true;
            }
            cv.notify_all();
            worker.join();
        }
        if (failure) std::rethrow_exception(failure);
    }

    template <typename T> void open(Column<T>& c, const char* p) {
        h5::DatasetOptions o;
        o.chunk = {storage.chunk};
        o.extensible = true;
        o.gzip_level = storage.gzip_level;
        o.shuffle = storage.shuffle;
        auto& root = file.root();
        c.open(create_described(root, trace_schema().dataset(p), {0}, o), static_cast<std::size_t>(storage.chunk));
    }
};

TraceWriter::TraceWriter(const std::filesystem::path& path, TraceStorage storage) : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    m.path = path;
    m.storage = storage;
    m.file = h5::File::create(path);
    for (const auto& g : trace_schema().groups) m.file.root().create_group(g.substr(1));
    m.open(m.vehicle, "/records/vehicle");
    m.open(m.x, "/records/x");
    m.open(m.y, "/records/y");
    m.open(m.speed, "/records/speed");
    m.open(m.angle, "/records/angle");
    m.open(m.pos, "/records/pos");
    m.open(m.acceleration, "/records/acceleration");
    m.open(m.lane, "/records/lane");
    m.open(m.leader, "/records/leader");
    m.open(m.leader_gap, "/records/leader_gap");
    m.open(m.leader_speed, "/records/leader_speed");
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
    const int i = m.next_in;
    {
        std::unique_lock lock(m.mutex);
        m.cv.wait(lock, [&] { return !m.full[i] || m.failure; });
        if (m.failure) std::rethrow_exception(m.failure);
    }
    std::swap(m.slot[i], b);  // the reader gets the slot's old buffers back, capacity and all
    {
        std::lock_guard lock(m.mutex);
        m.full[i] = true;
    }
    m.cv.notify_all();
    m.next_in ^= 1;
}

std::string TraceWriter::finish(const ingest::FcdReader& reader, const ingest::CollisionLog* collisions,
                                const TraceSources& sources) {
    auto& m = *m_impl;
    if (m.finished) throw Error("TraceWriter::finish called twice");
    m.finished = true;
    m.join();
    const auto& s = trace_schema();
    const auto& sum = reader.summary();
    auto& root = m.file.root();

    std::map<std::string, std::string> known;
    known["/records/vehicle"] = m.vehicle.finish();
    known["/records/x"] = m.x.finish();
    known["/records/y"] = m.y.finish();
    known["/records/speed"] = m.speed.finish();
    known["/records/angle"] = m.angle.finish();
    known["/records/pos"] = m.pos.finish();
    known["/records/acceleration"] = m.acceleration.finish();
    known["/records/lane"] = m.lane.finish();
    known["/records/leader"] = m.leader.finish();
    known["/records/leader_gap"] = m.leader_gap.finish();
    known["/records/leader_speed"] = m.leader_speed.finish();

    // Small tables: written whole, contiguous.
    auto whole = [&](const char* p, std::uint64_t n) { return create_described(root, s.dataset(p), {n}, {}); };
    auto write_doubles = [&](const char* p, const std::vector<double>& v) {
        whole(p, v.size()).write(std::span<const double>(v));
    };
    auto write_ints = [&](const char* p, const std::vector<std::int32_t>& v) {
        whole(p, v.size()).write(std::span<const std::int32_t>(v));
    };
    auto write_strings = [&](const char* p, const std::vector<std::string>& v) {
        whole(p, v.size()).write_strings(std::span<const std::string>(v));
    };
    write_doubles("/steps/time", m.time);
    whole("/steps/offset", m.offset.size()).write(std::span<const std::uint64_t>(m.offset));

    const auto& ids = reader.vehicle_ids();
    const auto& types = reader.vehicle_types();
    std::vector<std::uint8_t> emergency(ids.size(), 0);
    const std::unordered_set<std::string> etypes(sources.emergency_types.begin(), sources.emergency_types.end());
    for (std::size_t i = 0; i < ids.size(); ++i) emergency[i] = etypes.count(types[i]) ? 1 : 0;
    write_strings("/vehicles/id", ids);
    write_strings("/vehicles/type", types);
    whole("/vehicles/emergency", emergency.size()).write_bools(emergency);
    write_strings("/lanes/id", reader.lane_ids());

    TraceCollisions c;
    if (collisions) {
        double previous = -std::numeric_limits<double>::infinity();
        for (const auto& row : collisions->rows) {
            // SUMO logs collisions in time order; the layout relies on it.
            if (row.time < previous) {
                throw Error(fmt::format("cannot use the collision at {}: its time {} is before the previous "
                                        "collision's {}",
                                        row.where, row.time, previous));
            }
            previous = row.time;
            const auto ci = reader.find_vehicle(row.collider);
            const auto vi = reader.find_vehicle(row.victim);
            if (ci < 0 || vi < 0) {
                const bool col = ci < 0;
                throw Error(fmt::format("cannot resolve {} '{}' of the collision at {}: {} never lists that vehicle",
                                        col ? "collider" : "victim", col ? row.collider : row.victim, row.where,
                                        sum.file_name));
            }
            // The step of that time; times are printed with the same digits in both files.
            const auto it = std::lower_bound(m.time.begin(), m.time.end(), row.time - 1e-9);
            const bool hit = it != m.time.end() && std::abs(*it - row.time) <= 1e-9;
            c.time.push_back(row.time);
            c.step.push_back(hit ? static_cast<std::int32_t>(it - m.time.begin()) : -1);
            c.collider.push_back(ci);
            c.victim.push_back(vi);
            c.type.push_back(row.type);
            c.lane.push_back(row.lane);
            c.pos.push_back(row.pos);
            c.collider_speed.push_back(row.collider_speed);
            c.victim_speed.push_back(row.victim_speed);
        }
    }
    write_doubles("/collisions/time", c.time);
    write_ints("/collisions/step", c.step);
    write_ints("/collisions/collider", c.collider);
    write_ints("/collisions/victim", c.victim);
    write_strings("/collisions/type", c.type);
    write_strings("/collisions/lane", c.lane);
    write_doubles("/collisions/pos", c.pos);
    write_doubles("/collisions/collider_speed", c.collider_speed);
    write_doubles("/collisions/victim_speed", c.victim_speed);

    root.set_attr("schema_version", s.version);
    root.set_attr("davn_version", version());
    root.set_attr("davn_commit", git_commit());
    root.set_attr("fcd_file", sum.file_name);
    root.set_attr("fcd_sha256", sum.sha256);
    root.set_attr("fcd_bytes", sum.file_bytes);
    root.set_attr("fcd_xml_bytes", sum.xml_bytes);
    root.set_attr("collisions_file", collisions ? collisions->file_name : std::string());
    root.set_attr("collisions_sha256", collisions ? collisions->sha256 : std::string());
    root.set_attr("manifest_sha256", sources.manifest_sha256);
    root.set_attr("sumo_version", sum.sumo_version);
    root.set_attr("step_length", sum.step_length);
    root.set_attr("uniform_steps", sum.uniform_steps);
    root.set_attr("time_first", sum.first_time);
    root.set_attr("time_last", sum.last_time);
    root.set_attr("step_count", static_cast<std::uint64_t>(m.time.size()));
    root.set_attr("record_count", m.offset.back());
    root.set_attr("vehicle_count", static_cast<std::uint64_t>(ids.size()));
    root.set_attr("lane_count", static_cast<std::uint64_t>(reader.lane_ids().size()));
    root.set_attr("collision_count", static_cast<std::uint64_t>(c.size()));
    root.set_attr("truncated", sum.truncated);
    const auto present = ingest::attribute_names(sum.present);
    root.set_attr("fcd_attributes", std::span<const std::string>(present));
    root.set_attr("ignored_attributes", std::span<const std::string>(sum.ignored_attributes));
    std::vector<std::string> et = sources.emergency_types;
    std::sort(et.begin(), et.end());
    et.erase(std::unique(et.begin(), et.end()), et.end());
    root.set_attr("emergency_types", std::span<const std::string>(et));

    const auto hash = h5::content_hash(m.file, s.provenance_attributes, known);
    root.set_attr("content_hash", hash);
    m.file.close();
    return hash;
}

// --- reading -----------------------------------------------------------------

struct TraceReader::Impl {
    h5::File file;
    std::vector<double> time;
    std::vector<std::uint64_t> offset;
    std::vector<std::string> ids, types, lanes;
    std::vector<std::uint8_t> emergency;
    TraceCollisions collisions;
    h5::Dataset vehicle, x, y, speed, lane, leader, leader_gap, leader_speed, angle, pos, acceleration;
};

TraceReader::TraceReader(const std::filesystem::path& path) : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    m.file = h5::File::open(path);
    const auto& root = m.file.root();
    if (!root.has_attr("schema_version") || root.attr_string("schema_version") != trace_schema_version)
        throw Error(fmt::format("cannot read '{}' as a trace: its schema_version is not {}", path.string(),
                                trace_schema_version));
    m.time = root.open_dataset("/steps/time").read<double>();
    m.offset = root.open_dataset("/steps/offset").read<std::uint64_t>();
    if (m.offset.size() != m.time.size() + 1)
        throw Error(fmt::format("cannot read '{}': /steps/offset has {} entries for {} steps", path.string(),
                                m.offset.size(), m.time.size()));
    m.ids = root.open_dataset("/vehicles/id").read_strings();
    m.types = root.open_dataset("/vehicles/type").read_strings();
    m.emergency = root.open_dataset("/vehicles/emergency").read<std::uint8_t>();
    m.lanes = root.open_dataset("/lanes/id").read_strings();
    auto& c = m.collisions;
    c.time = root.open_dataset("/collisions/time").read<double>();
    c.step = root.open_dataset("/collisions/step").read<std::int32_t>();
    c.collider = root.open_dataset("/collisions/collider").read<std::int32_t>();
    c.victim = root.open_dataset("/collisions/victim").read<std::int32_t>();
    c.type = root.open_dataset("/collisions/type").read_strings();
    c.lane = root.open_dataset("/collisions/lane").read_strings();
    c.pos = root.open_dataset("/collisions/pos").read<double>();
    c.collider_speed = root.open_dataset("/collisions/collider_speed").read<double>();
    c.victim_speed = root.open_dataset("/collisions/victim_speed").read<double>();
    m.vehicle = root.open_dataset("/records/vehicle");
    m.x = root.open_dataset("/records/x");
    m.y = root.open_dataset("/records/y");
    m.speed = root.open_dataset("/records/speed");
    m.lane = root.open_dataset("/records/lane");
    m.leader = root.open_dataset("/records/leader");
    m.leader_gap = root.open_dataset("/records/leader_gap");
    m.leader_speed = root.open_dataset("/records/leader_speed");
    m.angle = root.open_dataset("/records/angle");
    m.pos = root.open_dataset("/records/pos");
    m.acceleration = root.open_dataset("/records/acceleration");
    if (m.vehicle.size() != m.offset.back())
        throw Error(fmt::format("cannot read '{}': /records has {} rows, /steps/offset ends at {}", path.string(),
                                m.vehicle.size(), m.offset.back()));
}

TraceReader::~TraceReader() = default;
TraceReader::TraceReader(TraceReader&&) noexcept = default;
TraceReader& TraceReader::operator=(TraceReader&&) noexcept = default;

std::uint64_t TraceReader::step_count() const noexcept { return m_impl->time.size(); }
std::uint64_t TraceReader::record_count() const noexcept { return m_impl->offset.back(); }
double TraceReader::step_length() const { return m_impl->file.root().attr_double("step_length"); }
std::string TraceReader::content_hash() const { return m_impl->file.root().attr_string("content_hash"); }
bool TraceReader::truncated() const { return m_impl->file.root().attr_int("truncated") != 0; }
std::span<const double> TraceReader::times() const noexcept { return m_impl->time; }
std::span<const std::uint64_t> TraceReader::offsets() const noexcept { return m_impl->offset; }
const std::vector<std::string>& TraceReader::vehicle_ids() const noexcept { return m_impl->ids; }
const std::vector<std::string>& TraceReader::vehicle_types() const noexcept { return m_impl->types; }
std::span<const std::uint8_t> TraceReader::emergency() const noexcept { return m_impl->emergency; }
const std::vector<std::string>& TraceReader::lane_ids() const noexcept { return m_impl->lanes; }
const TraceCollisions& TraceReader::collisions() const noexcept { return m_impl->collisions; }
const h5::File& TraceReader::file() const noexcept { return m_impl->file; }

void TraceReader::read_steps(std::uint64_t first, std::uint64_t count, TraceRecords& out, unsigned columns) const {
    const auto& m = *m_impl;
    const std::uint64_t steps = m.time.size();
    if (first > steps || count > steps - first)
        throw Error(fmt::format("cannot read steps {}..{} of a trace with {} steps", first, first + count, steps));
    out.first_step = first;
    const std::uint64_t r0 = m.offset[first];
    const std::uint64_t r1 = m.offset[first + count];
    out.offset.resize(static_cast<std::size_t>(count + 1));
    for (std::uint64_t i = 0; i <= count; ++i) out.offset[i] = m.offset[first + i] - r0;
    const auto n = r1 - r0;
    auto get = [&](unsigned bit, const h5::Dataset& ds, auto& buf) {
        if ((columns & bit) && n > 0) ds.read_rows(r0, n, buf);
        else buf.clear();
    };
    get(col_vehicle, m.vehicle, out.vehicle);
    get(col_x, m.x, out.x);
    get(col_y, m.y, out.y);
    get(col_speed, m.speed, out.speed);
    get(col_lane, m.lane, out.lane);
    get(col_leader, m.leader, out.leader);
    get(col_leader_gap, m.leader_gap, out.leader_gap);
    get(col_leader_speed, m.leader_speed, out.leader_speed);
    get(col_angle, m.angle, out.angle);
    get(col_pos, m.pos, out.pos);
    get(col_acceleration, m.acceleration, out.acceleration);
}

} // namespace davn::pipeline
