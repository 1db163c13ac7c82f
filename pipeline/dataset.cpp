// SPDX-License-Identifier: MIT
#include "pipeline/dataset.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "pipeline/h5.hpp"
#include "pipeline/schema.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <csignal>
#include <cstdlib>

namespace davn::pipeline {

namespace {

// Steps per chunk of every time-indexed dataset, and records per chunk of
// /per_vehicle: large enough for few HDF5 calls, small enough to read a
// slice of an hour without inflating all of it.
constexpr std::uint64_t chunk_steps = 1024;
constexpr std::uint64_t chunk_records = 65536;

// Test hook: with DAVN_TEST_KILL_AFTER_CHUNKS=N the process kills itself
// (SIGKILL) after writing N chunks of steps, so tests can show that a run
// killed mid-write leaves nothing under the final name.
void chunk_written() {
    static const long kill_after = [] {
        const char* v = std::getenv("DAVN_TEST_KILL_AFTER_CHUNKS");
        return v != nullptr ? std::atol(v) : 0L;
    }();
    static long written = 0;
    if (kill_after > 0 && ++written >= kill_after) {
        std::raise(SIGKILL);
    }
}

h5::DatasetOptions chunked(std::vector<std::uint64_t> chunk) {
    h5::DatasetOptions o;
    o.chunk = std::move(chunk);
    o.extensible = true;
    o.gzip_level = 4;
    o.shuffle = true;
    o.fletcher32 = true;
    return o;
}

// A dataset fed value by value and written in whole rows.
template <typename T>
struct Column {
    h5::Dataset ds;
    std::vector<T> buf;
    bool boolean = false;

    void flush() {
        if (buf.empty()) {
            return;
        }
        if (boolean) {
            if constexpr (std::is_same_v<T, std::uint8_t>) {
                ds.append_bools(buf);
            }
        } else {
            ds.append(std::span<const T>(buf));
        }
        buf.clear();  // keeps the capacity: the next chunk reuses the memory
    }
};

} // namespace

std::span<const std::string> feature_names() {
    static const std::array<std::string, feature_count> names{
        "x", "y", "z", "heading", "vehicles", "mean_delay", "mean_energy", "mean_risky_time", "mean_blocking_time"};
    return names;
}

struct DatasetWriter::Impl {
    h5::File file;
    std::size_t uavs = 0;
    bool per_vehicle = false;
    std::uint64_t steps = 0;
    std::uint64_t records = 0;

    Column<double> time, observations;
    Column<std::int32_t> collisions, vehicles, uncovered, in_range;
    Column<double> d2v_mean, d2v_sum, d2d, move, delay1, delay2, miss, sojourn1, sojourn2;
    Column<std::uint8_t> unstable;

    Column<std::uint64_t> pv_offset;
    Column<std::int32_t> pv_vehicle, pv_serving;
    Column<double> pv_sinr, pv_rate, pv_delay, pv_risky, pv_blocking;

    template <typename T>
    void open(Column<T>& c, const std::string& path, std::vector<std::uint64_t> dims,
              std::vector<std::uint64_t> chunk) {
        const auto& spec = schema(dataset_schema_version).dataset(path);
        c.ds = create_described(file.root(), spec, std::move(dims), chunked(std::move(chunk)));
        c.boolean = spec.dtype == h5::Type::boolean;
    }

    void flush_steps() {
        time.flush();
        observations.flush();
        collisions.flush();
        vehicles.flush();
        uncovered.flush();
        in_range.flush();
        for (auto* c : {&d2v_mean, &d2v_sum, &d2d, &move, &delay1, &delay2, &miss, &sojourn1, &sojourn2}) {
            c->flush();
        }
        unstable.flush();
        chunk_written();
    }

    void flush_records() {
        pv_offset.flush();
        pv_vehicle.flush();
        pv_serving.flush();
        for (auto* c : {&pv_sinr, &pv_rate, &pv_delay, &pv_risky, &pv_blocking}) {
            c->flush();
        }
    }
};

DatasetWriter::DatasetWriter(const std::filesystem::path& path, const DatasetProvenance& prov, std::size_t uav_count,
                             bool per_vehicle)
    : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    m.uavs = uav_count;
    m.per_vehicle = per_vehicle;
    m.file = h5::File::create(path);
    auto& root = m.file.root();

    root.set_attr("schema_version", dataset_schema_version);
    root.set_attr("davn_version", version());
    root.set_attr("davn_commit", git_commit());
    root.set_attr("model_version", model_version);
    root.set_attr("config", prov.config_text);
    root.set_attr("config_sha256", sha256_hex(prov.config_text));
    root.set_attr("seed", prov.seed);
    root.set_attr("trace_content_hash", prov.trace_content_hash);
    root.set_attr("trace_sources", std::span<const std::string>(prov.trace_sources));
    root.set_attr("trace_truncated", prov.trace_truncated);
    root.set_attr("sumo_version", prov.sumo_version);
    root.set_attr("step_length", prov.step_length_s);
    root.set_attr("uav_count", static_cast<std::int64_t>(uav_count));
    root.set_attr("leader_attributes", prov.leader_attributes);
    root.set_attr("per_vehicle", per_vehicle);

    root.create_group("details");
    const std::uint64_t U = uav_count;
    const std::uint64_t F = feature_count;

    {
        // The fixed axes, written whole.
        std::vector<std::int32_t> uav_numbers(U);
        for (std::uint64_t i = 0; i < U; ++i) {
            uav_numbers[i] = static_cast<std::int32_t>(i + 1);
        }
        auto uav = create_described(root, schema(dataset_schema_version).dataset("/uav"), {U}, {});
        uav.write(std::span<const std::int32_t>(uav_numbers));
        auto feature = create_described(root, schema(dataset_schema_version).dataset("/feature"), {F}, {});
        feature.write_strings(feature_names());
    }

    m.open(m.time, "/time", {0}, {chunk_steps});
    m.open(m.observations, "/observations", {0, U, F}, {chunk_steps, U, F});
    {
        const auto names = feature_names();
        m.observations.ds.set_attr("features", std::span<const std::string>(names.data(), names.size()));
    }
    m.open(m.collisions, "/collisions", {0}, {chunk_steps});
    m.open(m.vehicles, "/details/vehicles", {0}, {chunk_steps});
    m.open(m.uncovered, "/details/uncovered_vehicles", {0}, {chunk_steps});
    m.open(m.in_range, "/details/vehicles_in_range", {0, U}, {chunk_steps, U});
    m.open(m.d2v_mean, "/details/energy_d2v_mean", {0, U}, {chunk_steps, U});
    m.open(m.d2v_sum, "/details/energy_d2v_sum", {0, U}, {chunk_steps, U});
    m.open(m.d2d, "/details/energy_d2d", {0, U}, {chunk_steps, U});
    m.open(m.move, "/details/energy_move", {0, U}, {chunk_steps, U});
    m.open(m.delay1, "/details/delay_safety_mean", {0, U}, {chunk_steps, U});
    m.open(m.delay2, "/details/delay_state_mean", {0, U}, {chunk_steps, U});
    m.open(m.miss, "/details/deadline_miss_share", {0, U}, {chunk_steps, U});
    m.open(m.sojourn1, "/details/queue_sojourn_safety", {0, U}, {chunk_steps, U});
    m.open(m.sojourn2, "/details/queue_sojourn_state", {0, U}, {chunk_steps, U});
    m.open(m.unstable, "/details/queue_unstable", {0, U}, {chunk_steps, U});

    if (per_vehicle) {
        root.create_group("per_vehicle");
        m.open(m.pv_offset, "/per_vehicle/offset", {0}, {chunk_records});
        m.open(m.pv_vehicle, "/per_vehicle/vehicle", {0}, {chunk_records});
        m.open(m.pv_serving, "/per_vehicle/serving_uav", {0}, {chunk_records});
        m.open(m.pv_sinr, "/per_vehicle/sinr", {0}, {chunk_records});
        m.open(m.pv_rate, "/per_vehicle/rate", {0}, {chunk_records});
        m.open(m.pv_delay, "/per_vehicle/delay", {0}, {chunk_records});
        m.open(m.pv_risky, "/per_vehicle/risky_time", {0}, {chunk_records});
        m.open(m.pv_blocking, "/per_vehicle/blocking_time", {0}, {chunk_records});
        m.pv_offset.buf.push_back(0);
    }
}

DatasetWriter::~DatasetWriter() = default;

void DatasetWriter::add_step(double time_s, const UavStep& uavs, const models::StepResult& r, std::int32_t collisions,
                             std::uint32_t vehicles, std::span<const std::uint32_t> vehicle,
                             std::span<const double> risky_time_s, std::span<const double> blocking_time_s) {
    auto& m = *m_impl;
    const auto U = m.uavs;
    if (uavs.x_m.size() != U || r.vehicles.size() != U) {
        throw Error(fmt::format("dataset step {}: {} UAVs given, {} expected", m.steps, r.vehicles.size(), U));
    }
    m.time.buf.push_back(time_s);
    m.collisions.buf.push_back(collisions);
    m.vehicles.buf.push_back(static_cast<std::int32_t>(vehicles));
    m.uncovered.buf.push_back(static_cast<std::int32_t>(r.uncovered));
    for (std::size_t i = 0; i < U; ++i) {
        const std::array<double, feature_count> o{uavs.x_m[i],
                                                  uavs.y_m[i],
                                                  uavs.z_m[i],
                                                  static_cast<double>(uavs.heading[i]),
                                                  static_cast<double>(r.vehicles[i]),
                                                  r.mean_delay_s[i],
                                                  r.mean_energy_j[i],
                                                  r.mean_risky_time_s[i],
                                                  r.mean_blocking_time_s[i]};
        m.observations.buf.insert(m.observations.buf.end(), o.begin(), o.end());
        m.in_range.buf.push_back(static_cast<std::int32_t>(r.in_range[i]));
        m.d2v_mean.buf.push_back(r.d2v_energy_mean_j[i]);
        m.d2v_sum.buf.push_back(r.d2v_energy_sum_j[i]);
        m.d2d.buf.push_back(r.d2d_energy_sum_j[i]);
        m.move.buf.push_back(r.move_energy_j[i]);
        m.delay1.buf.push_back(r.mean_delay1_s[i]);
        m.delay2.buf.push_back(r.mean_delay2_s[i]);
        m.miss.buf.push_back(r.miss_share[i]);
        m.sojourn1.buf.push_back(r.sojourn1_s[i]);
        m.sojourn2.buf.push_back(r.sojourn2_s[i]);
        m.unstable.buf.push_back(r.unstable[i]);
    }
    ++m.steps;
    if (m.steps % chunk_steps == 0) {
        m.flush_steps();
    }

    if (m.per_vehicle) {
        const auto n = vehicle.size();
        m.records += n;
        m.pv_offset.buf.push_back(m.records);
        for (std::size_t j = 0; j < n; ++j) {
            m.pv_vehicle.buf.push_back(static_cast<std::int32_t>(vehicle[j]));
            m.pv_serving.buf.push_back(r.serving[j]);
            m.pv_sinr.buf.push_back(r.sinr[j]);
            m.pv_rate.buf.push_back(r.rate_bps[j]);
            m.pv_delay.buf.push_back(r.delay_s[j]);
            m.pv_risky.buf.push_back(risky_time_s.empty() ? std::nan("") : risky_time_s[j]);
            m.pv_blocking.buf.push_back(blocking_time_s.empty() ? std::nan("") : blocking_time_s[j]);
        }
        if (m.pv_vehicle.buf.size() >= chunk_records) {
            m.flush_records();
        }
    }
}

void DatasetWriter::finish() {
    auto& m = *m_impl;
    m.flush_steps();
    if (m.per_vehicle) {
        m.flush_records();
    }
    auto& root = m.file.root();
    auto time = root.open_dataset("/time");
    auto uav = root.open_dataset("/uav");
    auto feature = root.open_dataset("/feature");
    time.make_scale("time");
    uav.make_scale("uav");
    feature.make_scale("feature");
    for (const char* p : {"/observations", "/collisions", "/details/vehicles", "/details/uncovered_vehicles"}) {
        root.open_dataset(p).attach_scale(time, 0);
    }
    m.observations.ds.attach_scale(uav, 1);
    m.observations.ds.attach_scale(feature, 2);
    for (const char* p : {"/details/vehicles_in_range", "/details/energy_d2v_mean", "/details/energy_d2v_sum",
                          "/details/energy_d2d", "/details/energy_move", "/details/delay_safety_mean",
                          "/details/delay_state_mean", "/details/deadline_miss_share", "/details/queue_sojourn_safety",
                          "/details/queue_sojourn_state", "/details/queue_unstable"}) {
        auto ds = root.open_dataset(p);
        ds.attach_scale(time, 0);
        ds.attach_scale(uav, 1);
    }
    // Release every handle before the file closes, so close() sees no open objects.
    m = Impl{std::move(m.file)};
    m.file.close();
}

} // namespace davn::pipeline
