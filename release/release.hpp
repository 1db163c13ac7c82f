// SPDX-License-Identifier: MIT
#pragma once

// Archival releases: a sweep's datasets with the traces, runs and configs
// that made them, as a BagIt bag (release/bag.hpp) with a datasheet and
// citation metadata (release/metadata.hpp), and the bag's own record of
// what it holds, data/release.json (format davn-release/1), which
// `davn verify` checks the files against and regenerates from.

#include "traffic/parameters.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace davn::release {

inline constexpr const char* release_format = "davn-release/1";

// One SUMO run folder in the bag, data/runs/NAME/.
struct RunRecord {
    std::string name;                // "d075-s1"
    std::string job;                 // the run's job key (its manifest)
    traffic::RunInputs inputs;       // parameters, SUMO version, scenario hash
    bool fcd = true;                 // fcd.xml.gz is in the bag
};

// One trace, data/traces/NAME.h5 (repacked with gzip; same content hash).
struct TraceRecord {
    std::string name;
    std::string content_hash;
    std::optional<std::string> run;  // the run's name, when it came from one
    std::uint64_t steps = 0, records = 0, vehicles = 0;
};

// One dataset, data/datasets/NAME.h5, with its effective config,
// data/configs/NAME.toml.
struct DatasetRecord {
    std::string name;                // "d075-s1-report"
    std::string key;                 // the sweep's job key, or empty
    std::string trace;               // the trace's name
    std::string content_hash, config_sha256;
    std::string davn_version, davn_commit;  // the build that wrote it
    std::int64_t model_version = 0;
    std::uint64_t seed = 0, steps = 0;
    std::int64_t uavs = 0;
    std::string trajectory_source;
    nlohmann::json parameters = nlohmann::json::object();  // the sweep's, as in its index
    // For the datasheet: the dataset's score (pipeline/score.hpp) as JSON.
    nlohmann::json score = nlohmann::json::object();
};

struct ReleaseRecord {
    std::string name, version, date;  // date YYYY-MM-DD
    std::vector<std::string> creators;  // "Family, Given" for a person, else an organisation
    std::string publisher;
    std::string license;                // SPDX identifier
    std::string davn_version, davn_commit;  // the build that made the release
    // The sweep's own files under data/sweep/, when released from an index.
    std::string sweep_name;
    std::vector<std::string> sweep_files;
    std::vector<RunRecord> runs;
    std::vector<TraceRecord> traces;
    std::vector<DatasetRecord> datasets;

    const TraceRecord& trace(const std::string& wanted) const;
    const RunRecord* run_of(const TraceRecord& t) const;
};

nlohmann::json to_json(const ReleaseRecord& r);
// davn::Error naming `source` and the key when the text is no release record.
ReleaseRecord release_from_json(const std::string& text, const std::string& source);

// Paths inside the bag of each record's files.
std::string dataset_path(const DatasetRecord& d);  // "data/datasets/NAME.h5"
std::string config_path(const DatasetRecord& d);   // "data/configs/NAME.toml"
std::string trace_path(const TraceRecord& t);      // "data/traces/NAME.h5"
std::string run_path(const RunRecord& r);          // "data/runs/NAME"

struct ReleaseOptions {
    // A sweep's index.json, or datasets named directly (.h5): then each
    // one's trace must be among `traces` (found by content hash) and its run,
    // if any, among `runs` (found by the trace's manifest sha256).
    std::vector<std::filesystem::path> inputs;
    std::vector<std::filesystem::path> traces, runs;
    std::filesystem::path output;  // the bag's folder
    std::string name, version, date;
    std::vector<std::string> creators;  // default: "davn"
    std::string publisher;              // default: the first creator
    std::string license = "CC-BY-4.0";
    bool fcd = true;
    bool archive = false;
    bool force = false;
};

struct ReleaseResult {
    std::filesystem::path bag;
    std::optional<std::filesystem::path> archive;
    std::uintmax_t payload_bytes = 0;
    std::size_t files = 0;
    ReleaseRecord record;
};

// Makes the bag (and with `archive` NAME-VERSION.tar.gz beside it), under
// temporary names renamed when complete. Refuses (davn::Error naming it) a
// dataset that does not validate, a missing trace or run, a trace of
// another run, an existing output without `force`.
ReleaseResult make_release(const ReleaseOptions& options);

// YYYY-MM-DD of SOURCE_DATE_EPOCH (UTC), or nullopt when it is not set;
// davn::UsageError when it is no number.
std::optional<std::string> source_date();
// davn::UsageError unless `date` is a valid YYYY-MM-DD.
void check_date(const std::string& date);
// Seconds since 1970 of YYYY-MM-DD 00:00 UTC.
std::int64_t epoch_of(const std::string& date);

} // namespace davn::release
