// SPDX-License-Identifier: MIT
#pragma once

// croissant.json: a release described for machine learning, in Croissant
// 1.0 (http://mlcommons.org/croissant/1.0, JSON-LD) with the Responsible-AI
// vocabulary (http://mlcommons.org/croissant/RAI/1.0). Every payload file is
// a FileObject with its size and the sha256 the bag's manifest gives; the
// scores, the sweep's index and the features are record sets, whose fields
// are read from the files that hold them (data/release.json,
// data/sweep/index.json) or, for the features, given inline. The JSON-LD
// context is inline, so reading the file fetches nothing. Deterministic:
// the same record and payload give the same bytes.

#include "release/release.hpp"

#include <filesystem>
#include <string>

namespace davn::release {

// `bag` is the staged bag, its payload manifest written (finish_bag()).
std::string croissant_json(const ReleaseRecord& r, const std::filesystem::path& bag);

} // namespace davn::release
