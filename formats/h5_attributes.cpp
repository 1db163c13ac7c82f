// SPDX-License-Identifier: MIT
// The HDF5 layer: attributes of groups and datasets.
#include "formats/h5.hpp"

#include "common/error.hpp"
#include "formats/h5_detail.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace davn::formats::h5 {

using namespace detail;

void Object::write_attr(const std::string& name, Type stored, Type held, std::span<const std::uint64_t> dims,
                        const void* data) {
    const auto lock = lock_library();
    auto& obj = open_node(m_node, m_where).object();
    const auto what = [&](const char* verb) {
        return [&, verb] { return fmt::format("cannot {} attribute '{}' of {}", verb, name, m_where); };
    };
    guard(what("replace"), [&] {
        if (obj.attrExists(name)) {
            obj.removeAttr(name);
        }
    });
    const auto attr = guard(what("create"), [&] {
        return obj.createAttribute(name, file_type(stored), make_space({dims.begin(), dims.end()}));
    });
    // An empty list has no buffer, but H5Awrite refuses a null one.
    const std::uint64_t dummy = 0;
    guard(what("write"), [&] { attr.write(memory_type(held), data != nullptr ? data : &dummy); });
}

void Object::set_attr(const std::string& name, std::string_view value) {
    const std::string copy(value);
    const char* p = copy.c_str();
    write_attr(name, Type::string, Type::string, {}, &p);
}

void Object::set_attr(const std::string& name, double value) {
    write_attr(name, Type::float64, Type::float64, {}, &value);
}

void Object::set_attr(const std::string& name, std::int64_t value) {
    write_attr(name, Type::int64, Type::int64, {}, &value);
}

void Object::set_attr(const std::string& name, std::uint64_t value) {
    write_attr(name, Type::uint64, Type::uint64, {}, &value);
}

void Object::set_attr(const std::string& name, bool value) {
    const std::uint8_t v = value ? 1 : 0;
    write_attr(name, Type::boolean, Type::boolean, {}, &v);
}

void Object::set_attr(const std::string& name, std::span<const std::string> values) {
    const std::uint64_t n = values.size();
    write_attr(name, Type::string, Type::string, {&n, 1}, c_strings(values).data());
}

void Object::set_attr(const std::string& name, std::span<const double> values) {
    const std::uint64_t n = values.size();
    write_attr(name, Type::float64, Type::float64, {&n, 1}, values.data());
}

void Object::set_attr(const std::string& name, std::span<const std::int8_t> values) {
    const std::uint64_t n = values.size();
    write_attr(name, Type::int8, Type::int8, {&n, 1}, values.data());
}

void Object::set_flag(const std::string& name, bool value) {
    const std::int8_t v = value ? 1 : 0;
    write_attr(name, Type::int8, Type::int8, {}, &v);
}

void Object::set_attr(const std::string& name, const AttributeValue& value) {
    switch (value.type) {
    case Type::string:
        write_attr(name, Type::string, Type::string, value.dims, c_strings(value.strings).data());
        break;
    // Numbers as attr() holds them: float64 (exact for a float32 read), and
    // int64 (uint64 bit for bit), which HDF5 converts back exactly.
    case Type::float64:
    case Type::float32: write_attr(name, value.type, Type::float64, value.dims, value.numbers.data()); break;
    case Type::boolean: {
        const std::vector<std::uint8_t> flags(value.integers.begin(), value.integers.end());
        write_attr(name, Type::boolean, Type::boolean, value.dims, flags.data());
        break;
    }
    case Type::uint64: write_attr(name, Type::uint64, Type::uint64, value.dims, value.integers.data()); break;
    default: write_attr(name, value.type, Type::int64, value.dims, value.integers.data()); break;
    }
}

bool Object::has_attr(const std::string& name) const {
    const auto lock = lock_library();
    return guard([&] { return fmt::format("cannot look up attribute '{}' of {}", name, m_where); },
                 [&] { return open_node(m_node, m_where).object().attrExists(name); });
}

std::vector<std::string> Object::attr_names() const {
    const auto lock = lock_library();
    std::vector<std::string> names;
    guard([&] { return "cannot list attributes of " + m_where; }, [&] {
        open_node(m_node, m_where)
            .object()
            .iterateAttrs([](H5::H5Object&, const H5std_string name,
                             void* out) { static_cast<std::vector<std::string>*>(out)->push_back(name); },
                          nullptr, &names);
    });
    std::sort(names.begin(), names.end());
    return names;
}

AttributeValue Object::attr(const std::string& name) const {
    const auto lock = lock_library();
    const auto what = fmt::format("attribute '{}' of {}", name, m_where);
    if (!has_attr(name)) {
        throw Error(fmt::format("missing {}", what));
    }
    const auto a =
        guard("cannot open " + what, [&] { return open_node(m_node, m_where).object().openAttribute(name); });
    AttributeValue v;
    guard("cannot read " + what, [&] {
        const auto ft = a.getDataType();
        const auto space = a.getSpace();
        v.type = classify(ft, what);
        std::vector<hsize_t> dims;
        extent(space, dims);
        v.dims.assign(dims.begin(), dims.end());
        const auto n = static_cast<std::size_t>(space.getSimpleExtentNpoints());
        if (n == 0) {
            return;  // an empty list: nothing to read (and H5Aread refuses a null buffer)
        }
        switch (v.type) {
        case Type::string:
            v.strings = read_strings_with(ft, space, n, [&](const H5::DataType& mt, void* buf) { a.read(mt, buf); });
            break;
        case Type::float64:
        case Type::float32:
            v.numbers.resize(n);
            a.read(H5::PredType::NATIVE_DOUBLE, v.numbers.data());
            break;
        case Type::boolean: {
            std::vector<std::uint8_t> raw(n);
            a.read(bool_type(), raw.data());
            v.integers.assign(raw.begin(), raw.end());
            v.numbers.assign(raw.begin(), raw.end());
            break;
        }
        default:
            v.integers.resize(n);
            a.read(v.type == Type::uint64 ? H5::PredType::NATIVE_UINT64 : H5::PredType::NATIVE_INT64,
                   v.integers.data());
            v.numbers.assign(v.integers.begin(), v.integers.end());
            break;
        }
    });
    return v;
}

std::string Object::attr_string(const std::string& name) const {
    auto v = attr(name);
    if (v.type != Type::string || v.strings.size() != 1 || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not a string", name, where()));
    }
    return v.strings.front();
}

std::vector<std::string> Object::attr_strings(const std::string& name) const {
    auto v = attr(name);
    if (v.type != Type::string) {
        throw Error(fmt::format("attribute '{}' of {} is not a list of strings", name, where()));
    }
    return v.strings;
}

double Object::attr_double(const std::string& name) const {
    auto v = attr(name);
    if (v.numbers.size() != 1) {
        throw Error(fmt::format("attribute '{}' of {} is not a number", name, where()));
    }
    return v.numbers.front();
}

std::int64_t Object::attr_int(const std::string& name) const {
    auto v = attr(name);
    if (v.integers.size() != 1) {
        throw Error(fmt::format("attribute '{}' of {} is not an integer", name, where()));
    }
    return v.integers.front();
}

void Object::read_attr(const std::string& name, std::string& out) const { out = attr_string(name); }

void Object::read_attr(const std::string& name, std::vector<std::string>& out) const {
    const auto v = attr(name);
    if (v.type != Type::string || v.dims.size() != 1) {
        throw Error(fmt::format("attribute '{}' of {} is not a list of strings", name, where()));
    }
    out = v.strings;
}

void Object::read_attr(const std::string& name, double& out) const {
    const auto v = attr(name);
    if ((v.type != Type::float64 && v.type != Type::float32) || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not a number", name, where()));
    }
    out = v.numbers.front();
}

void Object::read_attr(const std::string& name, std::int64_t& out) const {
    const auto v = attr(name);
    if ((v.type != Type::int64 && v.type != Type::int32) || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not a signed integer", name, where()));
    }
    out = v.integers.front();
}

void Object::read_attr(const std::string& name, std::uint64_t& out) const {
    const auto v = attr(name);
    if (v.type != Type::uint64 || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not an unsigned integer", name, where()));
    }
    out = static_cast<std::uint64_t>(v.integers.front());
}

void Object::read_attr(const std::string& name, bool& out) const {
    const auto v = attr(name);
    if (v.type != Type::boolean || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not a boolean", name, where()));
    }
    out = v.integers.front() != 0;
}

void Object::read_flag(const std::string& name, bool& out) const {
    const auto v = attr(name);
    if (v.type != Type::int8 || !v.dims.empty() || (v.integers.front() != 0 && v.integers.front() != 1)) {
        throw Error(fmt::format("attribute '{}' of {} is not a flag (int8 0 or 1)", name, where()));
    }
    out = v.integers.front() != 0;
}

} // namespace davn::formats::h5
