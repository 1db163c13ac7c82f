// SPDX-License-Identifier: MIT
#pragma once

// `davn validate`: checks a trace or dataset against the layout it declares
// (formats/layout.hpp), plus the value invariants a layout cannot express
// in its description (served counts add up, heights stay within the stored
// config's bounds, ...).

#include "formats/validate.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace davn::pipeline {

using formats::Violation;

struct ValidationReport {
    std::string schema_version;  // empty if the file declares none
    std::vector<Violation> violations;
    std::string content_hash;    // canonical, without build provenance; empty if the file cannot be read
};

// Throws davn::Error only when the file cannot be opened as HDF5 at all.
// `quick`: the structure only (layout, dtypes, shapes, attributes), without
// reading the data: no value checks, invariants or content hash.
ValidationReport validate_file(const std::filesystem::path& path, bool quick = false);

} // namespace davn::pipeline
