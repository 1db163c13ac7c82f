// SPDX-License-Identifier: MIT
#pragma once

// A release's tag files, generated from its record and the staged bag: the
// datasheet (README.md), citation metadata (CITATION.cff, CFF 1.2;
// datacite.json, DataCite 4 properties) and the provenance graph
// (provenance.json, W3C PROV-JSON). Deterministic: no clock, no host.

#include "release/release.hpp"

#include <filesystem>
#include <string>

namespace davn::release {

// `bag` is the staged bag, whose payload the datasheet and provenance read
// (configs, file digests).
std::string datasheet(const ReleaseRecord& r, const std::filesystem::path& bag);
std::string citation_cff(const ReleaseRecord& r);
std::string datacite_json(const ReleaseRecord& r);
std::string provenance_json(const ReleaseRecord& r, const std::filesystem::path& bag);

} // namespace davn::release
