// SPDX-License-Identifier: MIT
#pragma once

// File layouts as described in schemas/*.json (compiled into the binary).
// Writers take dtypes, units and long names from here, each layout's C++
// column table is checked against it, and the validator (formats/validate.hpp)
// checks files against the same description, so code, description and files
// never drift. A released layout is never edited: a new layout is a new file
// (NAME-vN+1).

#include "formats/h5.hpp"

#include <filesystem>
#include <map>
#include <span>
#include <type_traits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace davn::formats {

struct ValueChecks {
    std::optional<double> min;
    std::optional<double> max;
    std::vector<double> allowed;
    bool finite = false;         // no NaN or infinity
    bool increasing = false;     // strictly, along the flattened data
    bool nondecreasing = false;
    std::string index_into;      // values index the first dimension of that dataset
    bool allow_minus_one = false;  // with index_into: -1 means "none"
    std::string equal_to;        // the same values as that dataset (a coordinate's copy)
    // CSR offsets into that dataset's first axis: the first entry 0, the last its size.
    std::string offsets_into;
};

struct AttributeSpec {
    std::string name;
    // string, string[], float64, float64[], int64, uint64, int8[], bool, or
    // flag: a scalar int8 0 or 1 (what netCDF reads of a boolean)
    std::string type;
    bool required = true;
    std::string units;
    std::string description;
    std::vector<std::string> allowed;  // a string attribute's values, when limited
};

struct DatasetSpec {
    std::string path;
    h5::Type dtype = h5::Type::float64;
    std::vector<std::string> shape;  // dimension names, "NAME+1", or integers
    std::string units;               // empty when `units_list` is used
    std::vector<std::string> units_list;  // per element of the last dimension
    std::vector<std::string> meanings;    // per element of the last dimension, when described
    std::string long_name;
    std::string description;
    bool required = true;
    ValueChecks checks;
    std::vector<AttributeSpec> attributes;  // beyond units and long_name
    // The netCDF dimension of each axis: a dimension scale of that name in the
    // dataset's own group, attached to the axis. A dataset whose dims are its
    // own name is that scale (a coordinate variable). Empty: not described.
    std::vector<std::string> dims;
    // A scale without values: netCDF-4's dimension that is not a variable.
    bool dimension_only = false;
    // An int8 flag dataset: the meanings of values 0, 1, ..., stored as the
    // CF attributes flag_values (int8[]) and flag_meanings (space-separated).
    std::vector<std::string> flags;

    // A dimension of its group: the dataset is the scale its one axis names.
    bool is_dimension() const;
    // The scale of dimension `dim`: the dataset of that name in this one's group.
    std::string scale_path(const std::string& dim) const;
    std::vector<std::int8_t> flag_values() const;  // 0, 1, ... one per flag
};

struct Layout {
    std::string version;  // "trace-v2": the value of the root attribute schema_version
    std::string title;
    std::string description;
    std::map<std::string, std::string> dimensions;  // name -> meaning
    // Root attributes that record how the file was made rather than what it
    // holds (the build, the source files' bytes): the canonical content hash
    // leaves them out, and the root attribute provenance_sha256 covers them.
    std::vector<std::string> provenance_attributes;
    std::vector<AttributeSpec> attributes;          // root attributes
    std::vector<std::string> groups;
    std::vector<DatasetSpec> datasets;

    const DatasetSpec& dataset(std::string_view path) const;  // throws if not described
};

// The layout of that version, e.g. "dataset-v1"; davn::Error if unknown.
const Layout& layout(std::string_view version);
std::vector<std::string> layout_versions();
// The layout `file` declares (its root attribute schema_version), or null
// when it declares none or one this build does not know.
const Layout* declared_layout(const h5::File& file);

// Creates the dataset `spec.path` with its dtype, `dims` and storage options,
// and sets its units, long_name and flag attributes from the description. A
// dimension_only dataset is h5::Group::create_dimension of dims[0] elements.
h5::Dataset create_described(h5::Group& root, const DatasetSpec& spec, std::vector<std::uint64_t> dims,
                             const h5::DatasetOptions& options);

// Makes each described dataset of `root` that is a dimension of its group
// (dims naming itself) a scale, then attaches the scales to the axes of the
// others as their dims say. Datasets absent from the file are skipped.
void attach_dimensions(h5::Group& root, const Layout& layout);

// One dataset of a layout's C++ column table: its path and the element type
// of the vector that holds it (std::uint8_t stands for bool and uint8).
struct ColumnDecl {
    std::string path;
    h5::Type type;
};
template <typename T> constexpr h5::Type column_type() {
    if constexpr (std::is_same_v<T, std::string>) {
        return h5::Type::string;
    } else {
        return h5::type_of<T>();
    }
}

// One root attribute of a layout's C++ attribute table.
struct AttributeDecl {
    std::string name;
    std::string type;  // as in the description: string, string[], float64, int64, uint64, bool, flag
    bool required = true;
};
template <typename T> constexpr const char* attribute_type() {
    if constexpr (std::is_same_v<T, std::string>) return "string";
    else if constexpr (std::is_same_v<T, std::vector<std::string>>) return "string[]";
    else if constexpr (std::is_same_v<T, double>) return "float64";
    else if constexpr (std::is_same_v<T, std::int64_t>) return "int64";
    else if constexpr (std::is_same_v<T, std::uint64_t>) return "uint64";
    else if constexpr (std::is_same_v<T, bool>) return "bool";  // or "flag", as a layout stores it
}

// A layout's C++ tables, checked against its description by check_table.
struct Table {
    std::vector<ColumnDecl> columns;
    std::vector<AttributeDecl> attributes;
};

// Checks a layout's C++ tables against its description: the same dataset
// paths with matching dtypes (an int8 column may read a layout's bool
// dataset, a uint8 one a bool or uint8 dataset), the same root attributes
// with matching types and required-ness. davn::Error listing every difference (a bug in davn,
// caught by the readers and writers at their first use and by a test).
void check_table(const Layout& layout, const Table& table);

// layout(version), after check_table(its description, table).
const Layout& checked_layout(std::string_view version, const Table& table);

// Opens `path` for reading as a file of layout `version` ("trace-v1"). A
// file of another kind is davn::Error saying what it is and what to do: a
// dataset given where a trace is expected, SUMO FCD XML not yet ingested, a
// file that is not HDF5 (formats/open.cpp tells them apart).
h5::File open_layout(const std::filesystem::path& path, std::string_view version);
// The same for a file of any of `versions` (of one kind, newest first).
h5::File open_layout(const std::filesystem::path& path, std::span<const std::string_view> versions);

} // namespace davn::formats
