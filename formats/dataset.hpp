// SPDX-License-Identifier: MIT
#pragma once

// Dataset files, layout dataset-v2 (schemas/dataset-v2.json,
// docs/DATASET.md): the writer the replay feeds one step at a time, and the
// reader the validator and later stages take whole columns from. The reader
// also reads dataset-v1, whose columns are the same.

#include "formats/run_record.hpp"
#include "models/step.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace davn::formats {

// The layout the writer writes, and every layout the reader reads, newest first.
inline constexpr const char* dataset_layout = "dataset-v2";
inline constexpr std::string_view dataset_layouts[] = {"dataset-v2", "dataset-v1"};
bool is_dataset_layout(std::string_view version);

// The observation features, in the order of /observations' last axis (D27).
inline constexpr std::size_t feature_count = 9;
std::span<const std::string> feature_names();

// The root attributes of a dataset.
struct DatasetInfo {
    std::string schema_version;
    std::string davn_version, davn_commit;
    std::string content_hash;   // stored at writing; not one of for_each_dataset_attribute's
    std::int64_t model_version = 0;
    std::string config;         // the effective config, normalised TOML
    std::string config_sha256;
    std::uint64_t seed = 0;     // dataset seed (D7)
    std::string trace_content_hash;
    std::vector<std::string> trace_sources;  // "name sha256"
    bool trace_truncated = false;
    std::string sumo_version;
    double step_length = 0.0;   // s
    std::int64_t uav_count = 0;
    bool leader_attributes = true;
    bool per_vehicle = false;
    // Where the UAVs' positions came from: "policy NAME" (trajectory.policy
    // of the config, D29) or "file NAME sha256 HEX" (a trajectory file, D28).
    std::string trajectory_source;
    // The traffic run of the trace (its traffic_* attributes), when it had one.
    RunRecord traffic;
};

// Calls f(name, info.member...) for every root attribute that every dataset
// has, in the order they are written (the traffic_* attributes are the run
// record's: formats/run_record.hpp). dataset-v1 stores the
// bools as HDF5 bools, dataset-v2 as flags (int8 0/1), which netCDF reads.
template <class F, class... I> void for_each_dataset_attribute(F&& f, I&&... i) {
    f("schema_version", i.schema_version...);
    f("davn_version", i.davn_version...);
    f("davn_commit", i.davn_commit...);
    f("model_version", i.model_version...);
    f("config", i.config...);
    f("config_sha256", i.config_sha256...);
    f("seed", i.seed...);
    f("trace_content_hash", i.trace_content_hash...);
    f("trace_sources", i.trace_sources...);
    f("trace_truncated", i.trace_truncated...);
    f("sumo_version", i.sumo_version...);
    f("step_length", i.step_length...);
    f("uav_count", i.uav_count...);
    f("leader_attributes", i.leader_attributes...);
    f("per_vehicle", i.per_vehicle...);
    f("trajectory_source", i.trajectory_source...);
}

// How a dataset's axes run: T steps, U UAVs, F features, N trace records.
enum class Axes { u, f, t, t_u, t_u_f, t_plus_1, n };

// Every column of a dataset (the same in dataset-v1 and -v2), each with the
// element type of its values.
template <template <class> class Slot> struct DatasetColumnsOf {
    Slot<std::int32_t> uav;               // [U] 1..U
    Slot<std::string> feature;            // [F]
    Slot<double> time;                    // [T]
    Slot<double> observations;            // [T, U, F]
    Slot<std::int32_t> collisions;        // [T]
    Slot<std::int32_t> vehicles;          // [T]
    Slot<std::int32_t> uncovered_vehicles;  // [T]
    Slot<std::int32_t> vehicles_in_range;   // [T, U]
    Slot<double> energy_d2v_mean, energy_d2v_sum, energy_d2d, energy_move;  // [T, U]
    Slot<double> delay_safety_mean, delay_state_mean, deadline_miss_share;  // [T, U]
    Slot<double> queue_sojourn_safety, queue_sojourn_state;                 // [T, U]
    Slot<std::int8_t> queue_unstable;     // [T, U] flag 0/1 (dataset-v1: bool)
    // Only with --per-vehicle.
    Slot<std::uint64_t> pv_offset;        // [T + 1]
    Slot<std::int32_t> pv_vehicle, pv_serving_uav;                          // [N]
    Slot<double> pv_sinr, pv_rate, pv_delay, pv_risky_time, pv_blocking_time; // [N]
};

struct DatasetColumn {
    const char* path;
    Axes axes;
};

// The one column table: calls f(column, c.member...) for every column, in
// the order they are written.
template <class F, class... C> void for_each_dataset_column(F&& f, C&&... c) {
    f(DatasetColumn{"/uav", Axes::u}, c.uav...);
    f(DatasetColumn{"/feature", Axes::f}, c.feature...);
    f(DatasetColumn{"/time", Axes::t}, c.time...);
    f(DatasetColumn{"/observations", Axes::t_u_f}, c.observations...);
    f(DatasetColumn{"/collisions", Axes::t}, c.collisions...);
    f(DatasetColumn{"/details/vehicles", Axes::t}, c.vehicles...);
    f(DatasetColumn{"/details/uncovered_vehicles", Axes::t}, c.uncovered_vehicles...);
    f(DatasetColumn{"/details/vehicles_in_range", Axes::t_u}, c.vehicles_in_range...);
    f(DatasetColumn{"/details/energy_d2v_mean", Axes::t_u}, c.energy_d2v_mean...);
    f(DatasetColumn{"/details/energy_d2v_sum", Axes::t_u}, c.energy_d2v_sum...);
    f(DatasetColumn{"/details/energy_d2d", Axes::t_u}, c.energy_d2d...);
    f(DatasetColumn{"/details/energy_move", Axes::t_u}, c.energy_move...);
    f(DatasetColumn{"/details/delay_safety_mean", Axes::t_u}, c.delay_safety_mean...);
    f(DatasetColumn{"/details/delay_state_mean", Axes::t_u}, c.delay_state_mean...);
    f(DatasetColumn{"/details/deadline_miss_share", Axes::t_u}, c.deadline_miss_share...);
    f(DatasetColumn{"/details/queue_sojourn_safety", Axes::t_u}, c.queue_sojourn_safety...);
    f(DatasetColumn{"/details/queue_sojourn_state", Axes::t_u}, c.queue_sojourn_state...);
    f(DatasetColumn{"/details/queue_unstable", Axes::t_u}, c.queue_unstable...);
    f(DatasetColumn{"/per_vehicle/offset", Axes::t_plus_1}, c.pv_offset...);
    f(DatasetColumn{"/per_vehicle/vehicle", Axes::n}, c.pv_vehicle...);
    f(DatasetColumn{"/per_vehicle/serving_uav", Axes::n}, c.pv_serving_uav...);
    f(DatasetColumn{"/per_vehicle/sinr", Axes::n}, c.pv_sinr...);
    f(DatasetColumn{"/per_vehicle/rate", Axes::n}, c.pv_rate...);
    f(DatasetColumn{"/per_vehicle/delay", Axes::n}, c.pv_delay...);
    f(DatasetColumn{"/per_vehicle/risky_time", Axes::n}, c.pv_risky_time...);
    f(DatasetColumn{"/per_vehicle/blocking_time", Axes::n}, c.pv_blocking_time...);
}

// What dataset-v2 holds beyond the columns: netCDF names a group's
// dimensions after the dimension scales in it, and xarray shows a group
// opened alone with its own variables only. So each group holds a scale for
// every dimension its datasets use: a copy of the coordinate (/time, /uav),
// or for an axis without values netCDF-4's dimension that is not a variable,
// which takes no storage. dataset-v1 has none of these.
struct DatasetScale {
    const char* path;
    Axes axes;
    const char* copy_of;  // the column whose values it holds; nullptr: a dimension without values
};
template <class F> void for_each_dataset_scale(F&& f) {
    f(DatasetScale{"/details/time", Axes::t, "/time"});
    f(DatasetScale{"/details/uav", Axes::u, "/uav"});
    f(DatasetScale{"/per_vehicle/time", Axes::t, "/time"});
    f(DatasetScale{"/per_vehicle/time_edge", Axes::t_plus_1, nullptr});
    f(DatasetScale{"/per_vehicle/record", Axes::n, nullptr});
}

template <class T> using DatasetValues = std::vector<T>;
// A dataset's values, row-major ([T, U, F] is (t * U + u) * F + f).
using DatasetColumns = DatasetColumnsOf<DatasetValues>;

// One step's UAV states, as the trajectory models give them.
struct UavStep {
    std::span<const double> x_m, y_m, z_m;
    std::span<const std::int8_t> heading;
};

// D27: UAV i's row of /observations (feature_count values, in the order of
// feature_names()) for a step's UAV states and kernel results.
void observation_row(const UavStep& uavs, const models::StepResult& result, std::size_t i, std::span<double> out);

struct DatasetWriterOptions {
    std::size_t uav_count = 0;
    bool per_vehicle = false;  // add /per_vehicle with one row per trace record
    // Called after each chunk of steps reaches the file, with the steps
    // written so far (progress; tests use it to stop a write midway).
    std::function<void(std::uint64_t steps)> on_chunk;
};

class DatasetWriter {
public:
    // Creates `path` (a temporary name: the caller renames it into place).
    // `provenance` gives the attributes that describe where the data came
    // from; the writer sets the layout's own (schema, build, model version,
    // config_sha256, uav_count, per_vehicle).
    DatasetWriter(const std::filesystem::path& path, DatasetInfo provenance, DatasetWriterOptions options);
    ~DatasetWriter();
    DatasetWriter(const DatasetWriter&) = delete;
    DatasetWriter& operator=(const DatasetWriter&) = delete;

    // Appends step t. `vehicle` (trace vehicle indices) and the per-vehicle
    // safety durations are used only with per_vehicle.
    void add_step(double time_s, const UavStep& uavs, const models::StepResult& result, std::int32_t collisions,
                  std::uint32_t vehicles, std::span<const std::uint32_t> vehicle,
                  std::span<const double> risky_time_s, std::span<const double> blocking_time_s);

    // Flushes, attaches dimension scales and closes; errors surface here.
    void finish();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

class DatasetReader {
public:
    // A file of any of dataset_layouts; davn::Error when it is not,
    // saying what it is.
    explicit DatasetReader(const std::filesystem::path& path);
    ~DatasetReader();
    DatasetReader(DatasetReader&&) noexcept;
    DatasetReader& operator=(DatasetReader&&) noexcept;

    const DatasetInfo& info() const noexcept;
    std::uint64_t steps() const;
    // The names of /observations' last axis, as the file states them.
    std::vector<std::string> observation_features() const;

    // Every column, whole; /per_vehicle only when asked for (it holds one row
    // per trace record) and present.
    DatasetColumns read(bool per_vehicle = false) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// A dataset layout's tables as declarations, for check_table(): the
// columns, and for dataset-v2 the scales; the bools as that layout stores them.
struct Table;
Table dataset_table(std::string_view version = dataset_layout);

} // namespace davn::formats
