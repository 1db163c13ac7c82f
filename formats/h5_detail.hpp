// SPDX-License-Identifier: MIT
#pragma once

// Inside the HDF5 layer (formats/h5.cpp, h5_attributes.cpp, h5_dataset.cpp):
// the library's lock, its errors as davn::Error, our types as HDF5's, and
// the nodes that hold the H5:: objects. Included by those files alone.

#include "formats/h5.hpp"

#include <H5Cpp.h>

#include <cstring>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace davn::formats::h5::detail {

// Every call into HDF5 holds it (formats/h5.cpp says why).
std::unique_lock<std::recursive_mutex> lock_library();

// davn::Error "<what>: <HDF5's reason>", the reason that HDF5's error stack
// gave for this thread's last failed call; forgets that failure.
[[noreturn]] void fail(const std::string& what);
// Forgets this thread's last failure, one that is no error (HDF5's answer
// "no" to a question).
void forget_failure() noexcept;

// Runs `body`; an HDF5 failure in it (H5::Exception) is fail(what). `what`
// is a string, or on the hot paths a function that makes it only then.
template <typename What, typename Body> auto guard(const What& what, Body&& body) -> decltype(body()) {
    try {
        return body();
    } catch (const H5::Exception&) {
        if constexpr (std::is_invocable_v<const What&>) {
            fail(what());
        } else {
            fail(what);
        }
    }
}

// The same for the C API, used where the C++ API has no call
// (docs/DEVELOPING.md lists them): a negative result is a failure.
template <typename R> R check(R rc, const std::string& what) {
    if (rc < 0) {
        fail(what);
    }
    return rc;
}

const H5::DataType& file_type(Type t);    // as stored: fixed little-endian
const H5::DataType& memory_type(Type t);  // as held in memory
const H5::StrType& string_type();         // variable-length UTF-8
const H5::EnumType& bool_type();          // h5py's numpy bool
Type classify(const H5::DataType& type, const std::string& where);

// The extent of `space` into `out`, a buffer the caller may reuse.
void extent(const H5::DataSpace& space, std::vector<hsize_t>& out);
H5::DataSpace make_space(const std::vector<hsize_t>& dims, const hsize_t* max = nullptr);
std::string join_path(const std::string& where, const std::string& name);
// The pointer array HDF5 writes variable-length strings from.
std::vector<const char*> c_strings(std::span<const std::string> values);

// The `n` strings of an attribute or dataset of file type `type` and extent
// `space`, which read(memory type, buffer) reads.
template <typename Read>
std::vector<std::string> read_strings_with(const H5::DataType& type, const H5::DataSpace& space, std::size_t n,
                                           Read&& read) {
    std::vector<std::string> out;
    out.reserve(n);
    if (n == 0) {
        return out;  // nothing to read (and HDF5 refuses a null buffer)
    }
    if (type.isVariableStr()) {
        std::vector<char*> ptrs(n, nullptr);
        read(string_type(), ptrs.data());
        for (const char* p : ptrs) {
            out.emplace_back(p != nullptr ? p : "");
        }
        H5::DataSet::vlenReclaim(ptrs.data(), string_type(), space);  // the library's copies
        return out;
    }
    // Fixed-length strings (written by other tools).
    const auto size = type.getSize();
    std::vector<char> raw(n * size + 1, '\0');
    read(type, raw.data());
    for (std::size_t i = 0; i < n; ++i) {
        out.emplace_back(raw.data() + i * size, strnlen(raw.data() + i * size, size));
    }
    return out;
}

struct Node {
    virtual ~Node() = default;
    virtual H5::H5Object& object() = 0;
    virtual void close() = 0;  // H5::Exception on failure
};

struct GroupNode final : Node {
    explicit GroupNode(H5::Group g) : group(std::move(g)) {}
    H5::H5Object& object() override { return group; }
    void close() override { group.close(); }
    H5::Group group;
};

struct DatasetNode final : Node {
    explicit DatasetNode(H5::DataSet d) : dataset(std::move(d)) {}
    H5::H5Object& object() override { return dataset; }
    void close() override { dataset.close(); }
    H5::DataSet dataset;
    std::optional<Type> type;                  // read once: a dataset's type never changes
    std::vector<hsize_t> shape, start, count;  // append() and read_rows() reuse them
};

struct FileNode final : Node {
    explicit FileNode(H5::H5File f) : file(std::move(f)) {}
    H5::H5Object& object() override { return file; }
    void close() override { file.close(); }
    H5::H5File file;
};

template <typename N, typename T> NodePtr make_node(T object) { return NodePtr(new N(std::move(object))); }

// Closes and frees `node`; false (and `node` kept) when HDF5 cannot close it.
bool close_node(Node* node) noexcept;

// The node of an object, davn::Error if it is not open.
Node& open_node(const NodePtr& node, const std::string& where);
inline H5::Group& group_of(const NodePtr& node, const std::string& where) {
    return static_cast<GroupNode&>(open_node(node, where)).group;
}
inline DatasetNode& dataset_of(const NodePtr& node, const std::string& where) {
    return static_cast<DatasetNode&>(open_node(node, where));
}

} // namespace davn::formats::h5::detail
