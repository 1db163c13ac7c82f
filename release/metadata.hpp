// SPDX-License-Identifier: MIT
#pragma once

// A release's tag files, generated from its record and the staged bag: the
// datasheet (README.md), citation metadata (CITATION.cff, CFF 1.2;
// datacite.json, DataCite 4 properties), the provenance graph
// (provenance.json, W3C PROV-JSON) and the machine-learning metadata
// (croissant.json, release/croissant.hpp). Deterministic: no clock, no host.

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

// The tag files by file name, in the order written. They read the bag's
// payload manifest (payload_digests()), so they are made after it; verify
// rebuilds them to check that they say what the record and the payload say.
std::vector<std::pair<std::string, std::string>> tag_files(const ReleaseRecord& r, const std::filesystem::path& bag);

// bag-info.txt's fields, Payload-Oxum left to finish_bag().
BagInfo bag_info(const ReleaseRecord& r);

// What the tag files say alike, each said once.
namespace detail {

std::string title(const ReleaseRecord& r);     // "NAME VERSION"
std::string abstract(const ReleaseRecord& r);  // the datasheet's first paragraph

// "Family, Given" is a person; anything else an organisation.
struct Creator {
    std::string name, family, given;
    bool person() const { return !family.empty(); }
};
Creator creator(const std::string& s);

// The legal code's URL of a licence davn knows by its SPDX identifier, or "".
std::string license_uri(const std::string& spdx);

inline constexpr const char* keywords[] = {"UAV placement", "drone-assisted vehicular network", "SUMO",
                                           "machine learning"};

// The report the model follows (davn docs/MODEL.md), and SUMO's paper:
// Lopez et al., Microscopic Traffic Simulation using SUMO, ITSC 2018.
inline constexpr const char* report_title = "Dataset Generation for Drone Optimal Placement Using Machine Learning";
inline constexpr const char* report_author_family = "Hao";
inline constexpr const char* report_author_given = "Jialin";
inline constexpr const char* report_publisher = "Télécom SudParis, Institut Polytechnique de Paris";
inline constexpr const char* report_year = "2022";
inline constexpr const char* sumo_doi = "10.1109/ITSC.2018.8569938";

// One row of the datasheet's table of the bag's contents.
struct BagEntry {
    std::string shown;   // the path(s) as the table shows them: "`data/datasets/NAME.h5`"
    std::string prefix;  // what the paths of its payload files begin with; "" for tag files
    std::string what;
};
std::vector<BagEntry> bag_contents(const ReleaseRecord& r);

// One feature of /observations' last axis, as the dataset layout gives it.
struct Feature {
    std::string name, unit, meaning;
};
std::vector<Feature> features();

// The datasheet's "Known limits", one sentence each. Reads the configs in `bag`.
std::vector<std::string> known_limits(const ReleaseRecord& r, const std::filesystem::path& bag);

} // namespace detail

} // namespace davn::release
