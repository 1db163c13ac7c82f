// SPDX-License-Identifier: MIT
#pragma once

// A release's tag files, generated from its record and the staged bag: the
// datasheet (README.md), citation metadata (CITATION.cff, CFF 1.2;
// datacite.json, DataCite 4 properties) and the provenance graph
// (provenance.json, W3C PROV-JSON). Deterministic: no clock, no host.

#include "release/bag.hpp"
#include "release/release.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace davn::release {

// `bag` is the staged bag, whose payload the datasheet and provenance read
// (configs, file digests).
std::string datasheet(const ReleaseRecord& r, const std::filesystem::path& bag);
std::string citation_cff(const ReleaseRecord& r);
std::string datacite_json(const ReleaseRecord& r);
std::string provenance_json(const ReleaseRecord& r, const std::filesystem::path& bag);

// A config's keys (dotted) and values as a person reads them: numbers in
// shortest form, strings bare, lists in brackets.
std::map<std::string, std::string> config_values(const std::string& toml_text);

// The four above by file name, in the order written. verify rebuilds them
// to check that they say what the record and the payload say.
std::vector<std::pair<std::string, std::string>> tag_files(const ReleaseRecord& r, const std::filesystem::path& bag);

// bag-info.txt's fields, Payload-Oxum left to finish_bag().
BagInfo bag_info(const ReleaseRecord& r);

} // namespace davn::release
