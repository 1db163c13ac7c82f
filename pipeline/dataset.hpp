// SPDX-License-Identifier: MIT
#pragma once

// Writes the dataset layout schemas/dataset-v1.json, one step at a time,
// buffering whole chunks so HDF5 sees few, large writes.

#include "models/step.hpp"
#include "pipeline/config.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace davn::pipeline {

// Version of the model equations: bump it whenever any output value of a
// replay can change, so content hashes of old and new datasets differ for a
// reason that is recorded.
inline constexpr std::int64_t model_version = 1;

inline constexpr const char* dataset_schema_version = "dataset-v1";

// The observation features, in the order of /observations' last axis (D27).
inline constexpr std::size_t feature_count = 9;
std::span<const std::string> feature_names();

// Where a dataset came from; all of it is stored as root attributes.
struct DatasetProvenance {
    std::string config_text;       // normalised_text(config)
    std::uint64_t seed = 1;
    std::string trace_content_hash;
    std::vector<std::string> trace_sources;  // "name sha256"
    bool trace_truncated = false;
    std::string sumo_version;
    double step_length_s = 0.4;
    bool leader_attributes = true;
};

// One step's UAV states, as the trajectory models give them.
struct UavStep {
    std::span<const double> x_m, y_m, z_m;
    std::span<const std::int8_t> heading;
};

class DatasetWriter {
public:
    // Creates `path` (a temporary name: the caller renames it into place).
    // `per_vehicle` adds /per_vehicle with one row per trace record.
    DatasetWriter(const std::filesystem::path& path, const DatasetProvenance& provenance, std::size_t uav_count,
                  bool per_vehicle);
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

} // namespace davn::pipeline
