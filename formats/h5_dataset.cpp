// SPDX-License-Identifier: MIT
// The HDF5 layer: datasets.
#include "formats/h5.hpp"

#include "common/error.hpp"
#include "formats/h5_detail.hpp"

#include <hdf5_hl.h>

#include <fmt/format.h>

#include <numeric>

namespace davn::formats::h5 {

using namespace detail;

Type Dataset::type() const {
    const auto lock = lock_library();
    auto& n = dataset_of(m_node, m_where);
    if (!n.type) {
        n.type = guard([&] { return "cannot read the type of " + m_where; },
                       [&] { return classify(n.dataset.getDataType(), m_where); });
    }
    return *n.type;
}

std::vector<std::uint64_t> Dataset::dims() const {
    const auto lock = lock_library();
    auto& n = dataset_of(m_node, m_where);
    guard([&] { return "cannot get the shape of " + m_where; }, [&] { extent(n.dataset.getSpace(), n.shape); });
    return {n.shape.begin(), n.shape.end()};
}

std::uint64_t Dataset::size() const {
    const auto d = dims();
    return std::accumulate(d.begin(), d.end(), std::uint64_t{1}, std::multiplies<>());
}

std::uint64_t Dataset::row_size() const {
    const auto lock = lock_library();
    auto& n = dataset_of(m_node, m_where);
    guard([&] { return "cannot get the shape of " + m_where; }, [&] { extent(n.dataset.getSpace(), n.shape); });
    return std::accumulate(n.shape.begin() + (n.shape.empty() ? 0 : 1), n.shape.end(), std::uint64_t{1},
                           std::multiplies<>());
}

std::string Dataset::filters() const {
    const auto lock = lock_library();
    return guard([&] { return "cannot list the filters of " + m_where; }, [&] {
        const auto dcpl = dataset_of(m_node, m_where).dataset.getCreatePlist();
        std::string out;
        for (int i = 0, n = dcpl.getNfilters(); i < n; ++i) {
            unsigned flags = 0, config = 0, vals[4] = {};
            std::size_t nvals = 4;
            char name[64] = {};
            const auto f = dcpl.getFilter(i, flags, nvals, vals, sizeof name, name, config);
            out += out.empty() ? "" : ",";
            if (f == H5Z_FILTER_DEFLATE) {
                out += fmt::format("deflate({})", nvals > 0 ? vals[0] : 0);
            } else if (f == H5Z_FILTER_SHUFFLE) {
                out += "shuffle";
            } else if (f == H5Z_FILTER_FLETCHER32) {
                out += "fletcher32";
            } else {
                out += name;
            }
        }
        return out;
    });
}

void Dataset::append_raw(Type t, const void* data, std::size_t values) {
    const auto lock = lock_library();
    auto& n = dataset_of(m_node, m_where);
    guard([&] { return "cannot append to " + m_where; }, [&] {
        extent(n.dataset.getSpace(), n.shape);
        if (n.shape.empty()) {
            throw Error(fmt::format("cannot append to {}: scalar dataset", m_where));
        }
        const auto row = std::accumulate(n.shape.begin() + 1, n.shape.end(), hsize_t{1}, std::multiplies<>());
        if (row == 0 || values % row != 0) {
            throw Error(fmt::format("cannot append to {}: {} values are not whole rows of {}", m_where, values, row));
        }
        if (values == 0) {
            return;
        }
        n.start.assign(n.shape.size(), 0);
        n.count = n.shape;
        n.start[0] = n.shape[0];
        n.count[0] = values / row;
        n.shape[0] += n.count[0];
        n.dataset.extend(n.shape.data());
        auto file_space = n.dataset.getSpace();
        file_space.selectHyperslab(H5S_SELECT_SET, n.count.data(), n.start.data());
        n.dataset.write(data, memory_type(t), make_space(n.count), file_space);
    });
}

void Dataset::write_raw(Type t, const void* data, std::size_t values) {
    const auto lock = lock_library();
    if (values != size()) {
        throw Error(fmt::format("cannot write {}: {} values for a dataset of {}", m_where, values, size()));
    }
    guard([&] { return "cannot write " + m_where; },
          [&] { dataset_of(m_node, m_where).dataset.write(data, memory_type(t)); });
}

void Dataset::append_strings(std::span<const std::string> values) {
    const auto ptrs = c_strings(values);
    append_raw(Type::string, ptrs.data(), ptrs.size());
}

void Dataset::write_strings(std::span<const std::string> values) {
    const auto ptrs = c_strings(values);
    write_raw(Type::string, ptrs.data(), ptrs.size());
}

void Dataset::read_rows_raw(Type t, std::uint64_t first, std::uint64_t count, void* out) const {
    const auto lock = lock_library();
    auto& n = dataset_of(m_node, m_where);
    const auto what = [&] { return fmt::format("cannot read rows {}..{} of {}", first, first + count, m_where); };
    // A boolean file type reads into uint8 or int8 memory through the same
    // enum (HDF5 converts no enum to integers): a flag as 0/1 either way.
    const Type mem = ((t == Type::uint8 || t == Type::int8) && type() == Type::boolean) ? Type::boolean : t;
    guard(what, [&] {
        auto file_space = n.dataset.getSpace();
        extent(file_space, n.shape);
        if (n.shape.empty()) {
            if (first != 0 || count != 1) {
                throw Error(what() + ": scalar dataset");
            }
            n.dataset.read(out, memory_type(mem));
            return;
        }
        if (first + count > n.shape[0]) {
            throw Error(fmt::format("{}: it has {} rows", what(), n.shape[0]));
        }
        if (count == 0) {
            return;
        }
        n.start.assign(n.shape.size(), 0);
        n.count = n.shape;
        n.start[0] = first;
        n.count[0] = count;
        file_space.selectHyperslab(H5S_SELECT_SET, n.count.data(), n.start.data());
        n.dataset.read(out, memory_type(mem), make_space(n.count), file_space);
    });
}

std::vector<std::string> Dataset::read_strings() const {
    const auto lock = lock_library();
    const auto& ds = dataset_of(m_node, m_where).dataset;
    return guard([&] { return "cannot read " + m_where; }, [&] {
        const auto space = ds.getSpace();
        return read_strings_with(ds.getDataType(), space, static_cast<std::size_t>(space.getSimpleExtentNpoints()),
                                 [&](const H5::DataType& mt, void* buf) { ds.read(buf, mt); });
    });
}

std::vector<std::byte> Dataset::read_bytes() const {
    const auto lock = lock_library();
    const Type t = type();
    std::vector<std::byte> bytes;
    if (t == Type::string) {
        for (const auto& s : read_strings()) {
            const auto* p = reinterpret_cast<const std::byte*>(s.data());
            bytes.insert(bytes.end(), p, p + s.size());
            bytes.push_back(std::byte{0});
        }
        return bytes;
    }
    bytes.resize(static_cast<std::size_t>(size()) * element_size(t));
    if (!bytes.empty()) {
        guard([&] { return "cannot read " + m_where; },
              [&] { dataset_of(m_node, m_where).dataset.read(bytes.data(), memory_type(t)); });
    }
    return bytes;
}

// Chunk locations and dimension scales have no C++ API: the C API on the
// dataset's identifier.

std::vector<Dataset::ChunkExtent> Dataset::chunk_extents() const {
    const auto lock = lock_library();
    const auto& ds = dataset_of(m_node, m_where).dataset;
    const auto what = "cannot count the chunks of " + m_where;
    const auto space = guard(what, [&] { return ds.getSpace(); });
    hsize_t n = 0;
    check(H5Dget_num_chunks(ds.getId(), space.getId(), &n), what);
    std::vector<ChunkExtent> out;
    out.reserve(n);
    for (hsize_t i = 0; i < n; ++i) {
        unsigned mask = 0;
        haddr_t addr = 0;
        hsize_t size = 0;
        check(H5Dget_chunk_info(ds.getId(), space.getId(), i, nullptr, &mask, &addr, &size),
              fmt::format("cannot locate chunk {} of {}", i, m_where));
        out.push_back({addr, size});
    }
    return out;
}

void Dataset::make_scale(const std::string& name) {
    const auto lock = lock_library();
    check(H5DSset_scale(dataset_of(m_node, m_where).dataset.getId(), name.c_str()),
          "cannot make a dimension scale of " + m_where);
}

void Dataset::attach_scale(const Dataset& scale, unsigned dim) {
    const auto lock = lock_library();
    check(H5DSattach_scale(dataset_of(m_node, m_where).dataset.getId(),
                           dataset_of(scale.m_node, scale.m_where).dataset.getId(), dim),
          fmt::format("cannot attach {} as scale {} of {}", scale.m_where, dim, m_where));
}

bool Dataset::is_scale() const {
    const auto lock = lock_library();
    return check(H5DSis_scale(dataset_of(m_node, m_where).dataset.getId()),
                 "cannot inspect the dimension scales of " + m_where) > 0;
}

std::vector<std::string> Dataset::attached_scales(unsigned dim) const {
    const auto lock = lock_library();
    const auto id = dataset_of(m_node, m_where).dataset.getId();
    std::vector<std::string> out;
    if (H5DSget_num_scales(id, dim) <= 0) {
        forget_failure();  // none attached (or no such dimension)
        return out;
    }
    int index = 0;
    check(H5DSiterate_scales(
              id, dim, &index,
              [](hid_t, unsigned, hid_t scale, void* data) -> herr_t {
                  try {
                      static_cast<std::vector<std::string>*>(data)->push_back(H5::DataSet(scale).getObjName());
                      return 0;
                  } catch (const H5::Exception&) {
                      return -1;
                  }
              },
              &out),
          fmt::format("cannot list the scales of dimension {} of {}", dim, m_where));
    return out;
}

} // namespace davn::formats::h5
