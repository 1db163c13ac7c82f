// SPDX-License-Identifier: MIT
#include "formats/dataset.hpp"

#include "common/error.hpp"
#include "common/handover.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "formats/column_writer.hpp"
#include "formats/detail.hpp"
#include "formats/h5.hpp"
#include "formats/hash.hpp"
#include "formats/layout.hpp"
#include "formats/trace.hpp"
#include "models/version.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <exception>
#include <pthread.h>
#include <thread>
#include <cmath>
#include <map>

namespace davn::formats {

namespace {

// Steps per chunk of every time-indexed dataset, and records per chunk of
// /per_vehicle: large enough for few HDF5 calls, small enough to read a
// slice of an hour without inflating all of it.
constexpr std::uint64_t chunk_steps = 1024;
constexpr std::uint64_t chunk_records = 65536;

// Each layout the reader reads (the writer's first), its tables checked
// against it at the first use.
const Layout& dataset_description(std::string_view version = dataset_layout) {
    static const auto checked = [] {
        std::vector<const Layout*> out;
        for (const auto v : dataset_layouts) out.push_back(&checked_layout(v, dataset_table(v)));
        return out;
    }();
    for (const auto* l : checked) {
        if (l->version == version) return *l;
    }
    throw Error(fmt::format("'{}' is not a dataset layout", version));
}

bool per_vehicle_column(Axes a) { return a == Axes::n || a == Axes::t_plus_1; }
bool fixed_axis(Axes a) { return a == Axes::u || a == Axes::f; }

// A root attribute the layout stores as a flag (int8 0/1) rather than a bool.
bool flag_attribute(const Layout& l, std::string_view name) {
    return std::any_of(l.attributes.begin(), l.attributes.end(),
                       [&](const AttributeSpec& a) { return a.name == name && a.type == "flag"; });
}

// The digest of `n` elements that are all zero bytes: a dimension without
// values reads as its fill value 0.
std::string zeros_digest(std::uint64_t bytes) {
    static const std::array<std::byte, 65536> zeros{};
    Sha256 h;
    for (std::uint64_t left = bytes; left > 0;) {
        const auto n = std::min<std::uint64_t>(left, zeros.size());
        h.update(std::span<const std::byte>(zeros.data(), n));
        left -= n;
    }
    return h.hex_digest();
}

// A column of the writer: values fill `buf` step by step; a hand-over
// makes them `out`, which the worker appends whole (one append per
// hand-over) while `buf` fills again.
template <typename T> struct ColumnSlot {
    std::vector<T> buf, out;
    detail::ColumnWriter<T> writer;

    void write_out() {
        writer.add(out);
        out.clear();  // keeps the capacity: the swap brings it back to `buf`
    }
};

} // namespace

std::span<const std::string> feature_names() {
    static const std::array<std::string, feature_count> names{
        "x", "y", "z", "heading", "vehicles", "mean_delay", "mean_energy", "mean_risky_time", "mean_blocking_time"};
    return names;
}

void observation_row(const UavStep& uavs, const models::StepResult& r, std::size_t i, std::span<double> out) {
    const std::array<double, feature_count> o{uavs.x_m[i],
                                              uavs.y_m[i],
                                              uavs.z_m[i],
                                              static_cast<double>(uavs.heading[i]),
                                              static_cast<double>(r.vehicles[i]),
                                              r.mean_delay_s[i],
                                              r.mean_energy_j[i],
                                              r.mean_risky_time_s[i],
                                              r.mean_blocking_time_s[i]};
    std::copy(o.begin(), o.end(), out.begin());
}

bool is_dataset_layout(std::string_view version) {
    return std::find(std::begin(dataset_layouts), std::end(dataset_layouts), version) != std::end(dataset_layouts);
}

Table dataset_table(std::string_view version) {
    // dataset-v1 has no scales beyond the root's, and stores bools as bools.
    const bool v1 = version == "dataset-v1";
    Table out;
    DatasetColumns c;
    for_each_dataset_column(
        [&]<class T>(const DatasetColumn& col, const std::vector<T>&) {
            out.columns.push_back({col.path, column_type<T>()});
        },
        c);
    if (!v1) {
        for_each_dataset_scale([&](const DatasetScale& s) {
            h5::Type t = h5::Type::float32;  // what h5::Group::create_dimension makes
            for (const auto& col : out.columns) {
                if (s.copy_of != nullptr && col.path == s.copy_of) t = col.type;
            }
            out.columns.push_back({s.path, t});
        });
    }
    DatasetInfo info;
    for_each_dataset_attribute(
        [&]<class T>(const char* name, const T&) {
            const std::string type = std::is_same_v<T, bool> && !v1 ? "flag" : attribute_type<T>();
            out.attributes.push_back({name, type});
        },
        info);
    out.attributes.push_back({content_hash_attribute, attribute_type<std::string>()});
    out.attributes.push_back({provenance_hash_attribute, attribute_type<std::string>()});
    detail::append_run_attributes(out, layout(version));
    return out;
}

// --- writing -----------------------------------------------------------------

struct DatasetWriter::Impl {
    h5::File file;
    DatasetWriterOptions options;
    std::uint64_t steps = 0;
    std::uint64_t records = 0;
    DatasetColumnsOf<ColumnSlot> columns;

    // Chunks reach HDF5 on a second thread while the next ones fill: full
    // buffers are swapped with the written ones (no copy, no allocation) and
    // written there, one hand-over at a time: the worker hands back the one
    // token once it has written a job's buffers.
    enum class Job { steps, records };
    struct Work {
        Job job = Job::steps;
        std::uint64_t steps = 0;
    };
    struct Token {};
    std::thread worker;
    Handover<Work> jobs{1};
    Handover<Token> idle{1};

    static bool of_job(Job j, Axes a) {
        return j == Job::records ? per_vehicle_column(a) : !per_vehicle_column(a) && !fixed_axis(a);
    }

    // Waits until the last hand-over is written; rethrows its failure.
    void wait_idle() {
        if (auto token = idle.pop()) idle.push(*token);
    }

    void hand_over(Job j) {
        const auto token = idle.pop();  // the last hand-over is written; rethrows its failure
        if (!token) throw Error("cannot write the dataset: its writer has stopped");
        for_each_dataset_column(
            [&](const DatasetColumn& c, auto& w) {
                if (of_job(j, c.axes)) std::swap(w.buf, w.out);
            },
            columns);
        jobs.push({j, steps});
    }

    void run() {
        try {
            while (const auto w = jobs.pop()) {
                for_each_dataset_column(
                    [&](const DatasetColumn& c, auto& col) {
                        if (of_job(w->job, c.axes)) col.write_out();
                    },
                    columns);
                if (w->job == Job::steps && options.on_chunk) options.on_chunk(w->steps);
                idle.push({});
            }
        } catch (...) {
            idle.fail(std::current_exception());
            jobs.fail(std::current_exception());
        }
    }

    void stop() {
        if (!worker.joinable()) return;
        jobs.close();
        worker.join();
    }

    void flush_steps() { hand_over(Job::steps); }
    void flush_records() { hand_over(Job::records); }
};

DatasetWriter::DatasetWriter(const std::filesystem::path& path, DatasetInfo prov, DatasetWriterOptions options)
    : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    const auto& d = dataset_description();
    m.options = std::move(options);
    const std::uint64_t U = m.options.uav_count;
    const std::uint64_t F = feature_count;
    m.file = h5::File::create(path);
    auto& root = m.file.root();

    prov.schema_version = d.version;
    prov.davn_version = version();
    prov.davn_commit = git_commit();
    prov.model_version = models::model_version;
    prov.config_sha256 = sha256_hex(prov.config);
    prov.uav_count = static_cast<std::int64_t>(U);
    prov.per_vehicle = m.options.per_vehicle;
    for_each_dataset_attribute(
        [&]<class T>(const char* name, const T& value) {
            if constexpr (std::is_same_v<T, bool>) {
                if (flag_attribute(d, name)) {
                    root.set_flag(name, value);
                    return;
                }
            }
            root.set_attr(name, value);
        },
        prov);
    detail::write_run_record(root, d, prov.traffic);

    // The shape and storage of a dataset of those axes.
    auto storage = [&](Axes axes, std::vector<std::uint64_t>& dims, h5::DatasetOptions& o) {
        o.extensible = true;
        o.gzip_level = 1;
        o.shuffle = true;
        o.fletcher32 = true;
        dims = {0};
        o.chunk = {per_vehicle_column(axes) ? chunk_records : chunk_steps};
        if (axes == Axes::t_u || axes == Axes::t_u_f) {
            dims.push_back(U);
            o.chunk.push_back(U);
        }
        if (axes == Axes::t_u_f) {
            dims.push_back(F);
            o.chunk.push_back(F);
        }
    };

    root.create_group("details");
    bool per_vehicle_group = false;
    for_each_dataset_column(
        [&]<class T>(const DatasetColumn& c, ColumnSlot<T>& slot) {
            auto& w = slot.writer;
            if (per_vehicle_column(c.axes)) {
                if (!m.options.per_vehicle) {
                    return;
                }
                if (!per_vehicle_group) {
                    root.create_group("per_vehicle");
                    per_vehicle_group = true;
                }
            }
            const auto& spec = d.dataset(c.path);
            if constexpr (std::is_same_v<T, std::string>) {
                w.open(create_described(root, spec, {F}, {}));
                w.dataset().write_strings(feature_names());
                w.written(feature_names());
                return;
            } else if (c.axes == Axes::u) {
                std::vector<T> numbers(U);
                for (std::uint64_t i = 0; i < U; ++i) numbers[i] = static_cast<T>(i + 1);
                w.open(create_described(root, spec, {U}, {}));
                w.dataset().write(std::span<const T>(numbers));
                w.written(numbers);
                return;
            }
            h5::DatasetOptions o;
            std::vector<std::uint64_t> dims;
            storage(c.axes, dims, o);
            w.open(create_described(root, spec, std::move(dims), o));
            if (c.axes == Axes::t_u_f) {
                w.dataset().set_attr("features", feature_names());
            }
        },
        m.columns);
    // The coordinates' copies, stored as their originals and fed the same
    // values; the dimensions without values are made by finish().
    for_each_dataset_scale([&](const DatasetScale& s) {
        if (s.copy_of == nullptr || (std::string_view(s.path).starts_with("/per_vehicle/") && !per_vehicle_group)) {
            return;
        }
        const auto& spec = d.dataset(s.path);
        for_each_dataset_column(
            [&]<class T>(const DatasetColumn& c, ColumnSlot<T>& slot) {
                auto& w = slot.writer;
                if constexpr (!std::is_same_v<T, std::string>) {
                    if (std::string_view(c.path) != s.copy_of) {
                        return;
                    }
                    if (c.axes == Axes::u) {
                        auto copy = create_described(root, spec, w.dataset().dims(), {});
                        copy.write(std::span<const T>(w.dataset().template read<T>()));
                        w.add_copy(std::move(copy));
                        return;
                    }
                    h5::DatasetOptions o;
                    std::vector<std::uint64_t> dims;
                    storage(c.axes, dims, o);
                    w.add_copy(create_described(root, spec, std::move(dims), o));
                }
            },
            m.columns);
    });
    if (m.options.per_vehicle) {
        m.columns.pv_offset.buf.push_back(0);
    }
    m.idle.push({});
    m.worker = std::thread([impl = m_impl.get()] {
        pthread_setname_np(pthread_self(), "davn-write");
        impl->run();
    });
}

DatasetWriter::~DatasetWriter() {
    m_impl->stop();  // finish() surfaces errors; a writer dropped without it has failed already
}

void DatasetWriter::add_step(double time_s, const UavStep& uavs, const models::StepResult& r, std::int32_t collisions,
                             std::uint32_t vehicles, std::span<const std::uint32_t> vehicle,
                             std::span<const double> risky_time_s, std::span<const double> blocking_time_s) {
    auto& m = *m_impl;
    auto& c = m.columns;
    const auto U = m.options.uav_count;
    if (uavs.x_m.size() != U || r.vehicles.size() != U) {
        throw Error(fmt::format("dataset step {}: {} UAVs given, {} expected", m.steps, r.vehicles.size(), U));
    }
    c.time.buf.push_back(time_s);
    c.collisions.buf.push_back(collisions);
    c.vehicles.buf.push_back(static_cast<std::int32_t>(vehicles));
    c.uncovered_vehicles.buf.push_back(static_cast<std::int32_t>(r.uncovered));
    for (std::size_t i = 0; i < U; ++i) {
        std::array<double, feature_count> o;
        observation_row(uavs, r, i, o);
        c.observations.buf.insert(c.observations.buf.end(), o.begin(), o.end());
        c.vehicles_in_range.buf.push_back(static_cast<std::int32_t>(r.in_range[i]));
        c.energy_d2v_mean.buf.push_back(r.d2v_energy_mean_j[i]);
        c.energy_d2v_sum.buf.push_back(r.d2v_energy_sum_j[i]);
        c.energy_d2d.buf.push_back(r.d2d_energy_sum_j[i]);
        c.energy_move.buf.push_back(r.move_energy_j[i]);
        c.delay_safety_mean.buf.push_back(r.mean_delay1_s[i]);
        c.delay_state_mean.buf.push_back(r.mean_delay2_s[i]);
        c.deadline_miss_share.buf.push_back(r.miss_share[i]);
        c.queue_sojourn_safety.buf.push_back(r.sojourn1_s[i]);
        c.queue_sojourn_state.buf.push_back(r.sojourn2_s[i]);
        c.queue_unstable.buf.push_back(r.unstable[i]);
    }
    ++m.steps;
    if (m.steps % chunk_steps == 0) {
        m.flush_steps();
    }

    if (m.options.per_vehicle) {
        const auto n = vehicle.size();
        m.records += n;
        c.pv_offset.buf.push_back(m.records);
        for (std::size_t j = 0; j < n; ++j) {
            c.pv_vehicle.buf.push_back(static_cast<std::int32_t>(vehicle[j]));
            c.pv_serving_uav.buf.push_back(r.serving[j]);
            c.pv_sinr.buf.push_back(r.sinr[j]);
            c.pv_rate.buf.push_back(r.rate_bps[j]);
            c.pv_delay.buf.push_back(r.delay_s[j]);
            c.pv_risky_time.buf.push_back(risky_time_s.empty() ? std::nan("") : risky_time_s[j]);
            c.pv_blocking_time.buf.push_back(blocking_time_s.empty() ? std::nan("") : blocking_time_s[j]);
        }
        if (c.pv_vehicle.buf.size() >= chunk_records) {
            m.flush_records();
        }
    }
}

void DatasetWriter::finish() {
    auto& m = *m_impl;
    if (m.steps % chunk_steps != 0) {
        m.flush_steps();
    }
    if (m.options.per_vehicle) {
        m.flush_records();
    }
    m.wait_idle();
    m.stop();
    auto& c = m.columns;
    const auto& d = dataset_description();
    auto& root = m.file.root();
    std::map<std::string, std::string> known;
    // The dimensions without values, now that their sizes are known.
    if (m.options.per_vehicle) {
        for_each_dataset_scale([&](const DatasetScale& s) {
            if (s.copy_of != nullptr) return;
            const auto n = s.axes == Axes::t_plus_1 ? m.steps + 1 : m.records;
            auto ds = create_described(root, d.dataset(s.path), {n}, {});
            known[s.path] = zeros_digest(n * sizeof(float));
            ds.set_attr(h5::digest_attribute, known[s.path]);
        });
    }
    attach_dimensions(root, d);
    // Every column's digest, then the content hash from them.
    for_each_dataset_column(
        [&](const DatasetColumn& col, auto& w) {
            if (w.writer.is_open()) known[col.path] = w.writer.finish();
        },
        c);
    for_each_dataset_scale([&](const DatasetScale& s) {
        if (s.copy_of != nullptr && root.exists(s.path)) known[s.path] = known.at(s.copy_of);
    });
    // Release every handle before the file closes, so close() sees no open objects.
    for_each_dataset_column([](const DatasetColumn&, auto& w) { w.writer.release(); }, c);
    store_hashes(m.file, d, known);
    m.file.close();
}

// --- reading -----------------------------------------------------------------

struct DatasetReader::Impl {
    h5::File file;
    DatasetInfo info;
};

DatasetReader::DatasetReader(const std::filesystem::path& path) : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    dataset_description();
    m.file = open_layout(path, dataset_layouts);
    const auto& root = m.file.root();
    std::string version;
    root.read_attr("schema_version", version);
    const auto& d = dataset_description(version);
    for_each_dataset_attribute(
        [&]<class T>(const char* name, T& value) {
            if constexpr (std::is_same_v<T, bool>) {
                if (flag_attribute(d, name)) {
                    root.read_flag(name, value);
                    return;
                }
            }
            root.read_attr(name, value);
        },
        m.info);
    root.read_attr(content_hash_attribute, m.info.content_hash);
    m.info.traffic = detail::read_run_record(root, d);
    verify_hashes(m.file);
}

DatasetReader::~DatasetReader() = default;
DatasetReader::DatasetReader(DatasetReader&&) noexcept = default;
DatasetReader& DatasetReader::operator=(DatasetReader&&) noexcept = default;

const DatasetInfo& DatasetReader::info() const noexcept { return m_impl->info; }

std::uint64_t DatasetReader::steps() const { return m_impl->file.root().open_dataset("/time").size(); }

std::vector<std::string> DatasetReader::observation_features() const {
    return m_impl->file.root().open_dataset("/observations").attr_strings("features");
}

DatasetColumns DatasetReader::read(bool per_vehicle) const {
    const auto& root = m_impl->file.root();
    DatasetColumns out;
    for_each_dataset_column(
        [&]<class T>(const DatasetColumn& c, std::vector<T>& values) {
            if (per_vehicle_column(c.axes) && !(per_vehicle && root.exists(c.path))) {
                return;
            }
            const auto ds = root.open_dataset(c.path);
            if constexpr (std::is_same_v<T, std::string>) {
                values = ds.read_strings();
            } else {
                values = ds.read<T>();
            }
            // The values against the digest the writer stored (and opening proved).
            if (detail::values_digest<T>(values) != ds.attr_string(h5::digest_attribute)) {
                throw Error(fmt::format("cannot read {}: its values do not match their stored sha256: the file was "
                                        "damaged or changed after it was written",
                                        ds.where()));
            }
        },
        out);
    return out;
}

} // namespace davn::formats
