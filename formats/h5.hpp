// SPDX-License-Identifier: MIT
#pragma once

// The HDF5 layer: thin RAII classes over HDF5's C++ API, one checked call
// each, errors as davn::Error naming the file and object. Only the layer's
// own sources (formats/h5*.cpp, and formats/h5_detail.hpp that they share)
// include HDF5; nothing outside formats/ uses it.
//
// Every file is written so that the same content gives the same bytes:
// object time tracking is off for the file, its groups and datasets, and the
// library version bounds are fixed.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace davn::formats::h5 {

// `boolean` is stored as h5py stores numpy bool (an int8 enum FALSE/TRUE), in
// memory as std::uint8_t 0/1. netCDF cannot read that enum: layouts for
// netCDF tools store flags as `int8` 0/1 instead.
enum class Type { float64, float32, int32, int64, uint64, uint8, int8, boolean, string };

std::string_view type_name(Type t) noexcept;  // "float64", ...
Type type_from_name(std::string_view name);   // throws davn::Error

template <typename T> constexpr Type type_of();
template <> constexpr Type type_of<double>() { return Type::float64; }
template <> constexpr Type type_of<float>() { return Type::float32; }
template <> constexpr Type type_of<std::int32_t>() { return Type::int32; }
template <> constexpr Type type_of<std::int64_t>() { return Type::int64; }
template <> constexpr Type type_of<std::uint64_t>() { return Type::uint64; }
template <> constexpr Type type_of<std::uint8_t>() { return Type::uint8; }
template <> constexpr Type type_of<std::int8_t>() { return Type::int8; }

// Bytes of one element as the layer reads and writes it (a pointer for strings).
std::size_t element_size(Type t) noexcept;

namespace detail {

// The open HDF5 object behind a Group, Dataset or File (an H5:: object,
// formats/h5_detail.hpp), closed under the library's lock when freed.
struct Node;
struct CloseNode {
    void operator()(Node* node) const noexcept;
};
using NodePtr = std::unique_ptr<Node, CloseNode>;

} // namespace detail

// An attribute value as read back, for generic code (validate, inspect, hash).
struct AttributeValue {
    Type type = Type::string;
    std::vector<std::uint64_t> dims;  // empty for a scalar
    std::vector<double> numbers;      // numeric types, converted
    std::vector<std::int64_t> integers;  // integer types, exact
    std::vector<std::string> strings;    // string type
};

// What attribute-carrying objects (groups, datasets) share.
class Object {
public:
    const std::string& where() const noexcept { return m_where; }  // "file.h5:/group/name"
    bool valid() const noexcept { return m_node != nullptr; }

    void set_attr(const std::string& name, std::string_view value);
    void set_attr(const std::string& name, const char* value) { set_attr(name, std::string_view(value)); }
    void set_attr(const std::string& name, double value);
    void set_attr(const std::string& name, std::int64_t value);
    void set_attr(const std::string& name, std::uint64_t value);
    void set_attr(const std::string& name, bool value);
    void set_attr(const std::string& name, std::span<const std::string> values);
    void set_attr(const std::string& name, std::span<const double> values);
    void set_attr(const std::string& name, std::span<const std::int8_t> values);
    // A flag as netCDF reads it: a scalar int8 0 or 1 (HDF5's bool enum is
    // invisible to netCDF).
    void set_flag(const std::string& name, bool value);
    // An attribute as attr() reads it: its type, shape and values.
    void set_attr(const std::string& name, const AttributeValue& value);

    bool has_attr(const std::string& name) const;
    std::vector<std::string> attr_names() const;  // in name order
    AttributeValue attr(const std::string& name) const;
    std::string attr_string(const std::string& name) const;
    std::vector<std::string> attr_strings(const std::string& name) const;
    double attr_double(const std::string& name) const;
    std::int64_t attr_int(const std::string& name) const;

    // Typed reads for attribute tables: the attribute must have exactly that
    // type (davn::Error naming it otherwise).
    void read_attr(const std::string& name, std::string& out) const;
    void read_attr(const std::string& name, std::vector<std::string>& out) const;
    void read_attr(const std::string& name, double& out) const;
    void read_attr(const std::string& name, std::int64_t& out) const;
    void read_attr(const std::string& name, std::uint64_t& out) const;
    void read_attr(const std::string& name, bool& out) const;
    void read_flag(const std::string& name, bool& out) const;  // an int8 0 or 1
    void set_attr(const std::string& name, const std::vector<std::string>& values) {
        set_attr(name, std::span<const std::string>(values));
    }

protected:
    Object() = default;
    Object(detail::NodePtr node, std::string where) : m_node(std::move(node)), m_where(std::move(where)) {}
    detail::NodePtr m_node;
    std::string m_where;

private:
    // Writes attribute `name` of type `stored` from values of type `held`.
    void write_attr(const std::string& name, Type stored, Type held, std::span<const std::uint64_t> dims,
                    const void* data);
};

struct DatasetOptions {
    std::vector<std::uint64_t> chunk;  // empty: contiguous (only for fixed shapes)
    int gzip_level = 0;                // 0: no deflate
    bool shuffle = false;
    bool fletcher32 = false;
    bool extensible = false;           // first dimension unlimited (append())
};

class Dataset : public Object {
public:
    Dataset() = default;

    Type type() const;
    std::vector<std::uint64_t> dims() const;
    std::uint64_t size() const;  // product of dims
    std::string filters() const;  // e.g. "shuffle,deflate(4),fletcher32"

    // Appends along the first dimension (the dataset must be extensible);
    // `values` holds whole rows.
    template <typename T> void append(std::span<const T> values) { append_raw(type_of<T>(), values.data(), values.size()); }
    void append_strings(std::span<const std::string> values);
    void append_bools(std::span<const std::uint8_t> values) { append_raw(Type::boolean, values.data(), values.size()); }

    // Writes the whole dataset at once (its size must match).
    template <typename T> void write(std::span<const T> values) { write_raw(type_of<T>(), values.data(), values.size()); }
    void write_strings(std::span<const std::string> values);
    void write_bools(std::span<const std::uint8_t> values) { write_raw(Type::boolean, values.data(), values.size()); }

    // Reads rows [first, first + count) along the first dimension into `out`
    // (resized to count * row size); the buffer is reused by the caller.
    // A boolean dataset reads as std::uint8_t 0/1.
    template <typename T> void read_rows(std::uint64_t first, std::uint64_t count, std::vector<T>& out) const {
        out.resize(static_cast<std::size_t>(count * row_size()));
        read_rows_raw(type_of<T>(), first, count, out.data());
    }
    template <typename T> std::vector<T> read() const {
        std::vector<T> out;
        const auto d = dims();
        read_rows(0, d.empty() ? 1 : d[0], out);
        return out;
    }
    std::vector<std::string> read_strings() const;

    // Raw bytes of the whole dataset in its file type, converted to native
    // little-endian layout; strings as their UTF-8 bytes each followed by NUL.
    std::vector<std::byte> read_bytes() const;

    // File offset and stored size of each chunk (chunked datasets), for
    // tools that check or repair storage.
    struct ChunkExtent {
        std::uint64_t offset;
        std::uint64_t size;
    };
    std::vector<ChunkExtent> chunk_extents() const;

    // Dimension scales (hdf5_hl).
    void make_scale(const std::string& name);
    void attach_scale(const Dataset& scale, unsigned dim);
    bool is_scale() const;
    // The paths of the scales attached to dimension `dim`.
    std::vector<std::string> attached_scales(unsigned dim) const;

private:
    friend class Group;
    Dataset(detail::NodePtr node, std::string where) : Object(std::move(node), std::move(where)) {}
    std::uint64_t row_size() const;
    void append_raw(Type t, const void* data, std::size_t n);
    void write_raw(Type t, const void* data, std::size_t n);
    void read_rows_raw(Type t, std::uint64_t first, std::uint64_t count, void* out) const;
};

class Group : public Object {
public:
    Group() = default;

    Group create_group(const std::string& name);
    Group open_group(const std::string& name) const;
    bool exists(const std::string& path) const;  // a link of that (relative or absolute) path

    Dataset create_dataset(const std::string& name, Type type, std::vector<std::uint64_t> dims,
                           const DatasetOptions& options = {});
    Dataset open_dataset(const std::string& path) const;

    // A dimension without values, as netCDF-4 writes one: a float32
    // dimension scale `name` of `size` elements that is never written, so it
    // takes no storage, and whose NAME attribute (dimension_only_name) tells
    // netCDF that it is a dimension but not a variable.
    Dataset create_dimension(const std::string& name, std::uint64_t size);

    // One-shot writes of a whole 1-D (or shaped) array.
    template <typename T>
    Dataset write(const std::string& name, std::span<const T> values, std::vector<std::uint64_t> dims = {},
                  const DatasetOptions& options = {}) {
        if (dims.empty()) {
            dims = {values.size()};
        }
        auto ds = create_dataset(name, type_of<T>(), std::move(dims), options);
        ds.write(values);
        return ds;
    }
    Dataset write_strings(const std::string& name, std::span<const std::string> values,
                          const DatasetOptions& options = {});

    // Names of the links in this group, in name order, and whether each is a group.
    struct Member {
        std::string name;
        bool is_group;
    };
    std::vector<Member> members() const;

private:
    friend class File;
    Group(detail::NodePtr node, std::string where) : Object(std::move(node), std::move(where)) {}
};

// True when `path` is an HDF5 file (by its signature).
bool is_hdf5(const std::filesystem::path& path);

class File {
public:
    // Creates (truncates) `path` for writing.
    static File create(const std::filesystem::path& path);
    static File open(const std::filesystem::path& path);  // read-only
    static File open_for_update(const std::filesystem::path& path);  // read-write, in place

    File() = default;
    Group& root() noexcept { return m_root; }
    const Group& root() const noexcept { return m_root; }
    const std::filesystem::path& path() const noexcept { return m_path; }

    // Flushes and closes, surfacing errors; the destructor closes silently.
    void close();

private:
    static File open_with(const std::filesystem::path& path, bool for_update);
    static File with_root(detail::NodePtr file, const std::filesystem::path& path);
    std::filesystem::path m_path;
    detail::NodePtr m_file;
    Group m_root;
};

// The NAME netCDF-4 gives a dimension scale that is not a variable (its own
// text, then the size as %10d); netCDF hides a scale whose NAME begins so.
inline constexpr const char* dimension_only_prefix = "This is a netCDF dimension but not a netCDF variable.";
std::string dimension_only_name(std::uint64_t size);

// Calls on_group(path, group) and on_dataset(path, dataset) for every
// object below `root`, depth first in name order: the one tree walk.
void visit(const Group& root, const std::function<void(const std::string&, const Group&)>& on_group,
           const std::function<void(const std::string&, const Dataset&)>& on_dataset);

// Every dataset path below `root`, depth first in name order.
std::vector<std::string> dataset_paths(const Group& root);

} // namespace davn::formats::h5
