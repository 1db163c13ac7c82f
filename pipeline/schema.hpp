// SPDX-License-Identifier: MIT
#pragma once

// File layouts as described in schemas/*.json (compiled into the binary).
// Writers take dtypes, units and long names from here, and the validator
// checks files against the same description, so the two never drift.
// A released layout is never edited: a new layout is a new file (NAME-vN+1).

#include "pipeline/h5.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace davn::pipeline {

struct ValueChecks {
    std::optional<double> min;
    std::optional<double> max;
    std::vector<double> allowed;
    bool finite = false;         // no NaN or infinity
    bool increasing = false;     // strictly, along the flattened data
    bool nondecreasing = false;
    std::string index_into;      // values index the first dimension of that dataset
    bool allow_minus_one = false;  // with index_into: -1 means "none"
};

struct AttributeSpec {
    std::string name;
    std::string type;  // string, string[], float64, float64[], int64, uint64, bool
    bool required = true;
    std::string units;
    std::string description;
};

struct DatasetSpec {
    std::string path;
    h5::Type dtype = h5::Type::float64;
    std::vector<std::string> shape;  // dimension names, "NAME+1", or integers
    std::string units;               // empty when `units_list` is used
    std::vector<std::string> units_list;  // per element of the last dimension
    std::string long_name;
    std::string description;
    bool required = true;
    ValueChecks checks;
    std::vector<AttributeSpec> attributes;  // beyond units and long_name
};

struct Schema {
    std::string version;  // "trace-v1": the value of the root attribute schema_version
    std::string title;
    std::string description;
    std::map<std::string, std::string> dimensions;  // name -> meaning
    // Root attributes that record the build rather than the content; the
    // canonical content hash leaves them out.
    std::vector<std::string> provenance_attributes;
    std::vector<AttributeSpec> attributes;          // root attributes
    std::vector<std::string> groups;
    std::vector<DatasetSpec> datasets;

    const DatasetSpec& dataset(std::string_view path) const;  // throws if not described
};

// The layout of that version, e.g. "dataset-v1"; davn::Error if unknown.
const Schema& schema(std::string_view version);
std::vector<std::string> schema_versions();

// Creates the dataset `spec.path` with its dtype, `dims` and storage options,
// and sets its units and long_name from the description.
h5::Dataset create_described(h5::Group& root, const DatasetSpec& spec, std::vector<std::uint64_t> dims,
                             const h5::DatasetOptions& options);

struct Violation {
    std::string where;  // "/records/x" or "/@schema_version"
    std::string what;
};

// Checks `file` against the schema its root attribute schema_version names:
// required groups, datasets, attributes, dtypes, shapes and value checks.
// Returns every violation found (empty when the file conforms).
std::vector<Violation> check_against_schema(const h5::File& file);

} // namespace davn::pipeline
