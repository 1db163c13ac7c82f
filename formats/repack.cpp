// SPDX-License-Identifier: MIT
#include "formats/repack.hpp"

#include "common/error.hpp"
#include "formats/h5.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace davn::formats::h5 {

namespace {

// Copies the attributes of `from` to `to` exactly: their types, shapes and
// values.
void copy_attributes(const Object& from, Object& to) {
    for (const auto& name : from.attr_names()) {
        if (name == "DIMENSION_LIST" || name == "REFERENCE_LIST") {
            throw Error(fmt::format("cannot repack {}: it has dimension scales, which repack does not copy",
                                    from.where()));
        }
        to.set_attr(name, from.attr(name));
    }
}

template <typename T> void copy_values(const Dataset& from, Dataset& to) {
    const auto values = from.read<T>();
    to.write(std::span<const T>(values));
}

// Copies one dataset's values into a new dataset `name` of `to`; numbers
// chunked by about 1 MiB of rows with shuffle, deflate and Fletcher32.
void copy_dataset(const Dataset& from, Group& to, const std::string& name, int gzip_level) {
    const auto dims = from.dims();
    const auto type = from.type();
    DatasetOptions o;
    // Strings stay contiguous, as written: HDF5's filters do not take
    // variable-length data, and the content hash covers them.
    if (!dims.empty() && type != Type::string) {
        std::uint64_t row = element_size(type);
        for (std::size_t k = 1; k < dims.size(); ++k) row *= std::max<std::uint64_t>(dims[k], 1);
        o.chunk.assign(dims.begin(), dims.end());
        for (auto& c : o.chunk) c = std::max<std::uint64_t>(c, 1);
        o.chunk[0] = std::clamp<std::uint64_t>((std::uint64_t{1} << 20) / std::max<std::uint64_t>(row, 1), 1,
                                               std::max<std::uint64_t>(dims[0], 1));
        o.shuffle = o.fletcher32 = true;
        o.gzip_level = gzip_level;
        o.extensible = true;  // so that a chunk may exceed an empty dataset
    }
    auto ds = to.create_dataset(name, type, dims, o);
    if (from.size() > 0) {
        switch (type) {
        case Type::float64: copy_values<double>(from, ds); break;
        case Type::float32: copy_values<float>(from, ds); break;
        case Type::int32: copy_values<std::int32_t>(from, ds); break;
        case Type::int64: copy_values<std::int64_t>(from, ds); break;
        case Type::uint64: copy_values<std::uint64_t>(from, ds); break;
        case Type::uint8: copy_values<std::uint8_t>(from, ds); break;
        case Type::int8: copy_values<std::int8_t>(from, ds); break;
        case Type::boolean: ds.write_bools(from.read<std::uint8_t>()); break;
        case Type::string: ds.write_strings(from.read_strings()); break;
        }
    }
    copy_attributes(from, ds);
}

void copy_group(const Group& from, Group& to, int gzip_level) {
    copy_attributes(from, to);
    for (const auto& m : from.members()) {
        if (m.is_group) {
            auto child = to.create_group(m.name);
            copy_group(from.open_group(m.name), child, gzip_level);
        } else {
            copy_dataset(from.open_dataset(m.name), to, m.name, gzip_level);
        }
    }
}

} // namespace

void repack(const std::filesystem::path& from, const std::filesystem::path& to, int gzip_level) {
    const auto src = File::open(from);
    auto dst = File::create(to);
    copy_group(src.root(), dst.root(), gzip_level);
    dst.close();
}

} // namespace davn::formats::h5
