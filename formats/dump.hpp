// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace davn::formats {

// A text dump of every group, attribute and dataset of an HDF5 file, for
// golden tests and review: depth first in name order; datasets of at most
// `full_limit` elements in full, larger ones as count, NaN count, min, max,
// sum, sha256 of their bytes and their first values. Numbers print in
// shortest round-trip form. Build provenance (davn_version, davn_commit,
// and provenance_sha256, which covers them)
// prints as "<build>" so the dump does not change with every commit.
std::string dump_h5(const std::filesystem::path& path, std::size_t full_limit = 200);

// `davn inspect`: a readable summary of a trace or dataset: its attributes,
// datasets with their shapes, and for a dataset each feature's min, mean
// and max per UAV.
std::string inspect_text(const std::filesystem::path& path);

} // namespace davn::formats
