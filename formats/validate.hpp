// SPDX-License-Identifier: MIT
#pragma once

// The validator: a file checked against the layout it declares
// (formats/layout.hpp) and its content against the hash it stores
// (formats/hash.hpp).

#include "formats/h5.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace davn::formats {

struct Violation {
    std::string where;  // "/records/x" or "/@schema_version"
    std::string what;
};

// Checks `file` against the layout its root attribute schema_version names:
// required groups, datasets, attributes, dtypes, shapes and, with `values`,
// the value checks (which read every dataset). Returns every violation
// found (empty when the file conforms).
std::vector<Violation> check_layout(const h5::File& file, bool values = true);

// What the layout check of a whole file finds.
struct LayoutCheck {
    std::string schema_version;  // empty if the file declares none
    std::vector<Violation> violations;
    std::string content_hash;    // canonical, empty if the file cannot be read
};
// check_layout() of the file at `path`; when `full`, with its value checks,
// and its canonical hash recomputed and compared with the content_hash the
// file stores (a difference is a violation). davn::Error only when the file
// cannot be opened as HDF5 at all.
LayoutCheck check_file(const std::filesystem::path& path, bool full = true);

} // namespace davn::formats
