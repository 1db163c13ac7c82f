// SPDX-License-Identifier: MIT
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace davn::release {

// What a release and its verification need of one trace or dataset, read
// in a child process (formats::read_isolated: a damaged file cannot crash
// davn) with the file's full validation: "schema_version", "violations"
// (a list of "where: what", empty when it validates), and when it
// validates "content_hash" and, for a trace, "manifest_sha256", "steps",
// "records", "vehicles" and "traffic" (its run's parameters, if any); for
// a dataset, its provenance ("trace_content_hash", "config",
// "config_sha256", "davn_version", "davn_commit", "model_version",
// "seed", "uavs", "trajectory_source"), "steps" and its "score"
// (pipeline/score.hpp). davn::Error when the file cannot be read at all.
nlohmann::json describe_file(const std::filesystem::path& path);

} // namespace davn::release
