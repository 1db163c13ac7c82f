// SPDX-License-Identifier: MIT
#include "formats/validate.hpp"

#include "common/error.hpp"
#include "common/text.hpp"
#include "formats/hash.hpp"
#include "formats/layout.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace davn::formats {

namespace {

bool attribute_matches(const h5::AttributeValue& v, std::string_view type) {
    const bool scalar = v.dims.empty();
    const bool list = v.dims.size() == 1;
    if (type == "string") return v.type == h5::Type::string && scalar;
    if (type == "string[]") return v.type == h5::Type::string && list;
    if (type == "float64") return (v.type == h5::Type::float64) && scalar;
    if (type == "float64[]") return (v.type == h5::Type::float64) && list;
    if (type == "int64") return (v.type == h5::Type::int64) && scalar;
    if (type == "uint64") return (v.type == h5::Type::uint64) && scalar;
    if (type == "int8[]") return v.type == h5::Type::int8 && list;
    if (type == "bool") return v.type == h5::Type::boolean && scalar;
    if (type == "flag") return v.type == h5::Type::int8 && scalar;
    return false;
}

std::string type_of_value(const h5::AttributeValue& v) {
    return fmt::format("{}{}", h5::type_name(v.type), v.dims.empty() ? "" : "[]");
}

void check_attributes(const h5::Object& obj, const std::string& where, const std::vector<AttributeSpec>& specs,
                      std::vector<Violation>& out) {
    for (const auto& a : specs) {
        const auto at = fmt::format("{}@{}", where, a.name);
        if (!obj.has_attr(a.name)) {
            if (a.required) {
                out.push_back({at, "missing required attribute"});
            }
            continue;
        }
        try {
            const auto v = obj.attr(a.name);
            if (!attribute_matches(v, a.type)) {
                out.push_back({at, fmt::format("has type {}, expected {}", type_of_value(v), a.type)});
            } else if (a.type == "flag" && v.integers.front() != 0 && v.integers.front() != 1) {
                out.push_back({at, fmt::format("is {}, a flag is 0 or 1", v.integers.front())});
            } else if (a.type == "string" && !a.allowed.empty() &&
                       std::find(a.allowed.begin(), a.allowed.end(), v.strings.front()) == a.allowed.end()) {
                out.push_back({at, fmt::format("is \"{}\", expected {}", v.strings.front(), quoted_choices(a.allowed))});
            }
        } catch (const Error& e) {
            out.push_back({at, e.what()});
        }
    }
}

// Dimension sizes bound by the first dataset that names them.
class Dims {
public:
    // Returns an error text, or empty when `size` agrees with `entry`.
    std::string bind(const std::string& entry, std::uint64_t size) {
        if (!entry.empty() && std::all_of(entry.begin(), entry.end(), ::isdigit)) {
            const auto want = std::stoull(entry);
            return want == size ? "" : fmt::format("has {} where the layout fixes {}", size, want);
        }
        std::string name = entry;
        std::uint64_t offset = 0;
        if (const auto plus = entry.find('+'); plus != std::string::npos) {
            name = entry.substr(0, plus);
            offset = std::stoull(entry.substr(plus + 1));
        }
        if (size < offset) {
            return fmt::format("has {} elements, fewer than {}", size, entry);
        }
        const auto value = size - offset;
        auto [it, inserted] = m_sizes.emplace(name, value);
        if (!inserted && it->second != value) {
            return fmt::format("has {} = {} where {} = {} elsewhere", entry, size, name, it->second);
        }
        return {};
    }

private:
    std::map<std::string, std::uint64_t> m_sizes;
};

void check_values(const h5::File& file, const DatasetSpec& spec, const h5::Dataset& ds, std::vector<Violation>& out) {
    const auto& c = spec.checks;
    if (!c.equal_to.empty()) {
        if (!file.root().exists(c.equal_to)) {
            out.push_back({spec.path, fmt::format("copies {}, which is missing", c.equal_to)});
        } else if (const auto other = file.root().open_dataset(c.equal_to);
                   other.type() != ds.type() || other.dims() != ds.dims() || other.read_bytes() != ds.read_bytes()) {
            out.push_back({spec.path, fmt::format("differs from {}, which it copies", c.equal_to)});
        }
    }
    // A flag's values are its flag_values.
    std::vector<double> allowed = c.allowed;
    for (std::size_t k = 0; k < spec.flags.size(); ++k) allowed.push_back(static_cast<double>(k));
    const bool any = c.min || c.max || !allowed.empty() || c.finite || c.increasing || c.nondecreasing ||
                     !c.index_into.empty() || !c.offsets_into.empty();
    if (!any || spec.dtype == h5::Type::string) {
        return;
    }
    const auto values = ds.read<double>();
    std::uint64_t limit = 0;
    if (!c.index_into.empty()) {
        if (!file.root().exists(c.index_into)) {
            out.push_back({spec.path, fmt::format("indexes {}, which is missing", c.index_into)});
            return;
        }
        const auto d = file.root().open_dataset(c.index_into).dims();
        limit = d.empty() ? 1 : d[0];
    }
    // Report the first offending element of each kind, with its count.
    struct Finding {
        std::size_t first = 0;
        std::size_t count = 0;
        double value = 0;
    };
    std::map<std::string, Finding> found;
    auto note = [&](const std::string& rule, std::size_t i, double v) {
        auto& f = found[rule];
        if (f.count++ == 0) {
            f.first = i;
            f.value = v;
        }
    };
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        if (std::isnan(v)) {
            if (c.finite || !c.index_into.empty()) note("is not finite", i, v);
            continue;  // NaN marks "no value" elsewhere; min/max do not apply
        }
        if (c.finite && !std::isfinite(v)) note("is not finite", i, v);
        if (c.min && v < *c.min) note(fmt::format("is below the minimum {}", *c.min), i, v);
        if (c.max && v > *c.max) note(fmt::format("is above the maximum {}", *c.max), i, v);
        if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
            note(fmt::format("is not one of {}", fmt::join(allowed, ", ")), i, v);
        }
        if (i > 0 && c.increasing && !(v > values[i - 1])) note("does not increase", i, v);
        if (i > 0 && c.nondecreasing && v < values[i - 1]) note("decreases", i, v);
        if (!c.index_into.empty()) {
            const bool none = c.allow_minus_one && v == -1;
            if (!none && (v < 0 || v >= static_cast<double>(limit) || v != std::floor(v))) {
                note(fmt::format("is not an index into {} ({} entries)", c.index_into, limit), i, v);
            }
        }
    }
    if (!c.offsets_into.empty()) {
        if (!file.root().exists(c.offsets_into)) {
            out.push_back({spec.path, fmt::format("holds offsets into {}, which is missing", c.offsets_into)});
        } else {
            const auto d = file.root().open_dataset(c.offsets_into).dims();
            const auto size = static_cast<double>(d.empty() ? 1 : d[0]);
            if (values.empty()) {
                out.push_back({spec.path, fmt::format("is empty: offsets into {} have at least one entry", c.offsets_into)});
            } else if (values.front() != 0) {
                out.push_back({spec.path, fmt::format("element 0 = {} is not 0: offsets into {} start at 0",
                                                      values.front(), c.offsets_into)});
            } else if (values.back() != size) {
                out.push_back({spec.path, fmt::format("element {} = {} is not the size of {} ({}): the last offset "
                                                      "ends it",
                                                      values.size() - 1, values.back(), c.offsets_into, size)});
            }
        }
    }
    for (const auto& [rule, f] : found) {
        out.push_back({spec.path, fmt::format("element {} = {} {}{}", f.first, f.value, rule,
                                              f.count > 1 ? fmt::format(" ({} elements in all)", f.count) : "")});
    }
}

// The flag attributes' values, and each axis's netCDF dimension: the scale
// of that name in the dataset's group, attached (or, for a dimension, the
// dataset itself a scale, named as netCDF wants a dimension without values).
void check_flags_and_dims(const h5::Group& root, const DatasetSpec& spec, const h5::Dataset& ds,
                          std::vector<Violation>& out) {
    if (!spec.flags.empty() && ds.has_attr("flag_values") && ds.has_attr("flag_meanings")) {
        const auto v = ds.attr("flag_values");
        const auto want = spec.flag_values();
        if (v.type != h5::Type::int8 || !std::equal(v.integers.begin(), v.integers.end(), want.begin(), want.end())) {
            out.push_back({spec.path + "@flag_values", fmt::format("is not [{}]", fmt::join(want, ", "))});
        }
        const auto meanings = fmt::format("{}", fmt::join(spec.flags, " "));
        if (ds.attr("flag_meanings").strings != std::vector<std::string>{meanings}) {
            out.push_back({spec.path + "@flag_meanings", fmt::format("is not \"{}\"", meanings)});
        }
    }
    if (spec.dims.empty()) {
        return;
    }
    if (ds.dims().size() != spec.dims.size()) {
        return;  // the rank is reported already
    }
    if (spec.is_dimension()) {
        if (!ds.is_scale()) {
            out.push_back({spec.path, fmt::format("is not a dimension scale (netCDF dimension {})", spec.dims[0])});
        } else if (spec.dimension_only) {
            const auto name = ds.has_attr("NAME") ? ds.attr_string("NAME") : std::string();
            if (!name.starts_with(h5::dimension_only_prefix)) {
                out.push_back({spec.path, "is not marked as a netCDF dimension without values (its NAME)"});
            }
        }
        return;
    }
    for (std::size_t i = 0; i < spec.dims.size(); ++i) {
        const auto want = spec.scale_path(spec.dims[i]);
        if (!root.exists(want)) {
            out.push_back({spec.path, fmt::format("axis {} needs the scale {}, which is missing", i, want)});
            continue;
        }
        const auto got = ds.attached_scales(static_cast<unsigned>(i));
        if (std::find(got.begin(), got.end(), want) == got.end()) {
            out.push_back({spec.path, fmt::format("axis {} is not attached to {} (netCDF dimension {})", i, want,
                                                  spec.dims[i])});
        }
    }
}

} // namespace

std::vector<Violation> check_layout(const h5::File& file, bool values) {
    std::vector<Violation> out;
    const auto& root = file.root();
    if (!root.has_attr("schema_version")) {
        out.push_back({"/@schema_version", "missing: the file declares no layout"});
        return out;
    }
    std::string version;
    try {
        version = root.attr_string("schema_version");
    } catch (const Error& e) {
        out.push_back({"/@schema_version", e.what()});
        return out;
    }
    const Layout* s = nullptr;
    try {
        s = &layout(version);
    } catch (const Error& e) {
        out.push_back({"/@schema_version", e.what()});
        return out;
    }
    check_attributes(root, "/", s->attributes, out);
    for (const auto& g : s->groups) {
        if (!root.exists(g)) {
            out.push_back({g, "missing required group"});
        }
    }
    Dims dims;
    for (const auto& spec : s->datasets) {
        if (!root.exists(spec.path)) {
            if (spec.required) {
                out.push_back({spec.path, "missing required dataset"});
            }
            continue;
        }
        h5::Dataset ds;
        try {
            ds = root.open_dataset(spec.path);
        } catch (const Error& e) {
            out.push_back({spec.path, e.what()});
            continue;
        }
        h5::Type t{};
        try {
            t = ds.type();
        } catch (const Error& e) {
            out.push_back({spec.path, e.what()});
            continue;
        }
        if (t != spec.dtype) {
            out.push_back({spec.path, fmt::format("has dtype {}, expected {}", h5::type_name(t), h5::type_name(spec.dtype))});
        }
        const auto d = ds.dims();
        if (d.size() != spec.shape.size()) {
            out.push_back({spec.path, fmt::format("has rank {}, expected {} ({})", d.size(), spec.shape.size(),
                                                  fmt::join(spec.shape, ", "))});
        } else {
            for (std::size_t i = 0; i < d.size(); ++i) {
                if (auto err = dims.bind(spec.shape[i], d[i]); !err.empty()) {
                    out.push_back({spec.path, fmt::format("dimension {} {}", i, err)});
                }
            }
        }
        std::vector<AttributeSpec> attrs = spec.attributes;
        attrs.push_back({"units", spec.units_list.empty() ? "string" : "string[]", true, "", "", {}});
        attrs.push_back({"long_name", "string", true, "", "", {}});
        if (!spec.flags.empty()) {
            attrs.push_back({"flag_values", "int8[]", true, "", "", {}});
            attrs.push_back({"flag_meanings", "string", true, "", "", {}});
        }
        check_attributes(ds, spec.path, attrs, out);
        try {
            check_flags_and_dims(root, spec, ds, out);
        } catch (const Error& e) {
            out.push_back({spec.path, e.what()});
        }
        if (values && t == spec.dtype) {
            try {
                check_values(file, spec, ds, out);
            } catch (const Error& e) {
                out.push_back({spec.path, e.what()});
            }
        }
    }
    return out;
}

LayoutCheck check_file(const std::filesystem::path& path, bool full) {
    const auto file = h5::File::open(path);
    LayoutCheck r;
    r.violations = check_layout(file, full);
    const auto& root = file.root();
    if (root.has_attr("schema_version")) {
        try {
            r.schema_version = root.attr_string("schema_version");
        } catch (const Error&) {
            // reported by check_layout
        }
    }
    if (!full) {
        return r;
    }
    try {
        r.content_hash = canonical_hash(file);
        // The content as written: the hashes stored then must be the hashes now.
        if (root.has_attr(content_hash_attribute) && root.attr_string(content_hash_attribute) != r.content_hash) {
            r.violations.push_back({"/@content_hash", fmt::format("is {}, but the content hashes to {}: the file was "
                                                                  "damaged or changed after it was written",
                                                                  root.attr_string(content_hash_attribute),
                                                                  r.content_hash)});
        }
        if (const auto* l = declared_layout(file); l && root.has_attr(provenance_hash_attribute)) {
            const auto prov = provenance_hash(file, *l);
            if (root.attr_string(provenance_hash_attribute) != prov) {
                r.violations.push_back(
                    {"/@provenance_sha256", fmt::format("is {}, but the provenance attributes hash to {}: the file "
                                                        "was damaged or changed after it was written",
                                                        root.attr_string(provenance_hash_attribute), prov)});
            }
        }
    } catch (const Error& e) {
        r.violations.push_back({"/", fmt::format("cannot read all content: {}", e.what())});
    }
    return r;
}

} // namespace davn::formats
