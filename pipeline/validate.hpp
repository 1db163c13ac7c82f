// SPDX-License-Identifier: MIT
#pragma once

// `davn validate` and `davn inspect`: checks a trace or dataset against the
// layout it declares, plus the value invariants a layout cannot express in
// its description (served counts add up, heights stay within bounds, ...).

#include "pipeline/schema.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace davn::pipeline {

struct ValidationReport {
    std::string schema_version;  // empty if the file declares none
    std::vector<Violation> violations;
    std::string content_hash;    // canonical, without build provenance; empty if the file cannot be read
};

// Throws davn::Error only when the file cannot be opened as HDF5 at all.
ValidationReport validate_file(const std::filesystem::path& path);

// The canonical content hash of a trace or dataset: every dataset and
// attribute except the layout's build-provenance attributes.
std::string canonical_hash(const std::filesystem::path& path);

// A readable summary: dimensions, provenance, per-feature min/mean/max.
std::string inspect_file(const std::filesystem::path& path);

} // namespace davn::pipeline
