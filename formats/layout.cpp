// SPDX-License-Identifier: MIT
#include "formats/layout.hpp"

#include "formats/hash.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "common/process.hpp"
#include "schemas/embedded.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

namespace davn::formats {

namespace {

using json = nlohmann::json;

std::string str(const json& j, const char* key, std::string fallback = {}) {
    return j.contains(key) ? j.at(key).get<std::string>() : std::move(fallback);
}

AttributeSpec parse_attribute(const json& j) {
    AttributeSpec a;
    a.name = j.at("name").get<std::string>();
    a.type = j.at("type").get<std::string>();
    a.required = j.value("required", true);
    a.units = str(j, "units");
    a.description = str(j, "description");
    return a;
}

Layout parse_layout(std::string_view name, const char* text) {
    Layout s;
    try {
        const auto j = json::parse(text);
        s.version = j.at("schema_version").get<std::string>();
        s.title = str(j, "title");
        s.description = str(j, "description");
        if (j.contains("dimensions")) {
            for (const auto& [k, v] : j.at("dimensions").items()) {
                s.dimensions[k] = v.get<std::string>();
            }
        }
        for (const auto& a : j.value("attributes", json::array())) {
            s.attributes.push_back(parse_attribute(a));
        }
        s.provenance_attributes = j.value("provenance_attributes", std::vector<std::string>{});
        for (const auto& g : j.value("groups", json::array())) {
            s.groups.push_back(g.get<std::string>());
        }
        for (const auto& d : j.at("datasets")) {
            DatasetSpec ds;
            ds.path = d.at("path").get<std::string>();
            ds.dtype = h5::type_from_name(d.at("dtype").get<std::string>());
            for (const auto& e : d.at("shape")) {
                ds.shape.push_back(e.is_number() ? std::to_string(e.get<long long>()) : e.get<std::string>());
            }
            if (d.contains("units") && d.at("units").is_array()) {
                ds.units_list = d.at("units").get<std::vector<std::string>>();
                ds.meanings = d.value("meanings", std::vector<std::string>{});
            } else {
                ds.units = str(d, "units");
            }
            ds.long_name = str(d, "long_name");
            ds.description = str(d, "description");
            ds.required = d.value("required", true);
            if (d.contains("checks")) {
                const auto& c = d.at("checks");
                if (c.contains("min")) ds.checks.min = c.at("min").get<double>();
                if (c.contains("max")) ds.checks.max = c.at("max").get<double>();
                ds.checks.allowed = c.value("allowed", std::vector<double>{});
                ds.checks.finite = c.value("finite", false);
                ds.checks.increasing = c.value("increasing", false);
                ds.checks.nondecreasing = c.value("nondecreasing", false);
                ds.checks.index_into = str(c, "index_into");
                ds.checks.allow_minus_one = c.value("allow_minus_one", false);
                ds.checks.equal_to = str(c, "equal_to");
            }
            ds.dims = d.value("dims", std::vector<std::string>{});
            ds.dimension_only = d.value("dimension_only", false);
            ds.flags = d.value("flags", std::vector<std::string>{});
            for (const auto& a : d.value("attributes", json::array())) {
                ds.attributes.push_back(parse_attribute(a));
            }
            s.datasets.push_back(std::move(ds));
        }
    } catch (const json::exception& e) {
        // A build-time file: a mistake here is a bug in davn, not user input.
        throw Error(fmt::format("cannot read schema '{}': {}", name, e.what()));
    }
    if (s.version != name) {
        throw Error(fmt::format("schema file '{}' declares schema_version '{}'", name, s.version));
    }
    return s;
}

const std::vector<Layout>& all_layouts() {
    static const std::vector<Layout> schemas = [] {
        std::vector<Layout> out;
        for (const auto* e = schemas::embedded_schemas(); e->name != nullptr; ++e) {
            if (std::string_view(e->name).find("-v") == std::string_view::npos) {
                continue;  // not a layout (e.g. a placeholder)
            }
            out.push_back(parse_layout(e->name, e->text));
        }
        return out;
    }();
    return schemas;
}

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
                     !c.index_into.empty();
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
    for (const auto& [rule, f] : found) {
        out.push_back({spec.path, fmt::format("element {} = {} {}{}", f.first, f.value, rule,
                                              f.count > 1 ? fmt::format(" ({} elements in all)", f.count) : "")});
    }
}

} // namespace

namespace {

std::vector<std::int8_t> flag_values(const DatasetSpec& spec) {
    std::vector<std::int8_t> v(spec.flags.size());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<std::int8_t>(k);
    return v;
}

std::string parent_group(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_name(const std::string& path) { return path.substr(path.rfind('/') + 1); }

std::string scale_path(const DatasetSpec& spec, const std::string& dim) {
    const auto g = parent_group(spec.path);
    return (g == "/" ? "" : g) + "/" + dim;
}

// A dimension of its group: the dataset is the scale its one axis names.
bool is_dimension(const DatasetSpec& spec) { return spec.dims.size() == 1 && spec.dims[0] == base_name(spec.path); }

// The flag attributes' values, and each axis's netCDF dimension: the scale
// of that name in the dataset's group, attached (or, for a dimension, the
// dataset itself a scale, named as netCDF wants a dimension without values).
void check_flags_and_dims(const h5::Group& root, const DatasetSpec& spec, const h5::Dataset& ds,
                          std::vector<Violation>& out) {
    if (!spec.flags.empty() && ds.has_attr("flag_values") && ds.has_attr("flag_meanings")) {
        const auto v = ds.attr("flag_values");
        const auto want = flag_values(spec);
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
    if (is_dimension(spec)) {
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
        const auto want = scale_path(spec, spec.dims[i]);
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

const DatasetSpec& Layout::dataset(std::string_view path) const {
    for (const auto& d : datasets) {
        if (d.path == path) {
            return d;
        }
    }
    throw Error(fmt::format("layout {} describes no dataset '{}'", version, path));
}

const Layout& layout(std::string_view version) {
    for (const auto& s : all_layouts()) {
        if (s.version == version) {
            return s;
        }
    }
    throw Error(fmt::format("unknown schema_version '{}' (this build knows {})", version,
                            fmt::join(layout_versions(), ", ")));
}

std::vector<std::string> layout_versions() {
    std::vector<std::string> out;
    for (const auto& s : all_layouts()) {
        out.push_back(s.version);
    }
    return out;
}

const Layout* declared_layout(const h5::File& file) {
    if (!file.root().has_attr("schema_version")) return nullptr;
    try {
        return &layout(file.root().attr_string("schema_version"));
    } catch (const Error&) {
        return nullptr;  // an unknown layout
    }
}

h5::Dataset create_described(h5::Group& root, const DatasetSpec& spec, std::vector<std::uint64_t> dims,
                             const h5::DatasetOptions& options) {
    if (spec.dimension_only && (dims.size() != 1 || !is_dimension(spec))) {
        throw Error(fmt::format("layout {}: a dimension without values needs one axis named after it", spec.path));
    }
    auto ds = spec.dimension_only ? root.create_dimension(spec.path, dims.front())
                                  : root.create_dataset(spec.path, spec.dtype, std::move(dims), options);
    if (!spec.units_list.empty()) {
        ds.set_attr("units", std::span<const std::string>(spec.units_list));
    } else {
        ds.set_attr("units", spec.units);
    }
    ds.set_attr("long_name", spec.long_name);
    if (!spec.flags.empty()) {
        const auto values = flag_values(spec);
        ds.set_attr("flag_values", std::span<const std::int8_t>(values));
        ds.set_attr("flag_meanings", fmt::format("{}", fmt::join(spec.flags, " ")));
    }
    return ds;
}

void attach_dimensions(h5::Group& root, const Layout& layout) {
    for (const auto& spec : layout.datasets) {
        if (!is_dimension(spec) || !root.exists(spec.path)) continue;
        auto ds = root.open_dataset(spec.path);
        if (!ds.is_scale()) ds.make_scale(spec.dims[0]);
    }
    for (const auto& spec : layout.datasets) {
        if (spec.dims.empty() || is_dimension(spec) || !root.exists(spec.path)) continue;
        auto ds = root.open_dataset(spec.path);
        for (std::size_t i = 0; i < spec.dims.size(); ++i) {
            ds.attach_scale(root.open_dataset(scale_path(spec, spec.dims[i])), static_cast<unsigned>(i));
        }
    }
}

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
        attrs.push_back({"units", spec.units_list.empty() ? "string" : "string[]", true, "", ""});
        attrs.push_back({"long_name", "string", true, "", ""});
        if (!spec.flags.empty()) {
            attrs.push_back({"flag_values", "int8[]", true, "", ""});
            attrs.push_back({"flag_meanings", "string", true, "", ""});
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

void check_table(const Layout& l, const Table& table) {
    std::vector<std::string> problems;
    for (const auto& c : table.columns) {
        const auto it = std::find_if(l.datasets.begin(), l.datasets.end(), [&](const auto& d) { return d.path == c.path; });
        if (it == l.datasets.end()) {
            problems.push_back(fmt::format("{} is in the table but not described", c.path));
            continue;
        }
        // Flags held as bytes read a layout's bool datasets (h5::Dataset's enum
        // reads), so one table serves the layouts that store them either way.
        const bool boolean_as_bytes =
            (c.type == h5::Type::uint8 || c.type == h5::Type::int8) && it->dtype == h5::Type::boolean;
        if (it->dtype != c.type && !boolean_as_bytes) {
            problems.push_back(fmt::format("{} is {} in the table but {} in the description", c.path,
                                           h5::type_name(c.type), h5::type_name(it->dtype)));
        }
    }
    for (const auto& d : l.datasets) {
        if (std::none_of(table.columns.begin(), table.columns.end(), [&](const auto& c) { return c.path == d.path; })) {
            problems.push_back(fmt::format("{} is described but not in the table", d.path));
        }
    }
    for (const auto& a : table.attributes) {
        const auto it =
            std::find_if(l.attributes.begin(), l.attributes.end(), [&](const auto& d) { return d.name == a.name; });
        if (it == l.attributes.end()) {
            problems.push_back(fmt::format("@{} is in the table but not described", a.name));
        } else if (it->type != a.type || it->required != a.required) {
            problems.push_back(fmt::format("@{} is {}{} in the table but {}{} in the description", a.name, a.type,
                                           a.required ? "" : " (optional)", it->type,
                                           it->required ? "" : " (optional)"));
        }
    }
    for (const auto& d : l.attributes) {
        if (std::none_of(table.attributes.begin(), table.attributes.end(),
                         [&](const auto& a) { return a.name == d.name; })) {
            problems.push_back(fmt::format("@{} is described but not in the table", d.name));
        }
    }
    if (!problems.empty()) {
        throw Error(fmt::format("the C++ table of {} disagrees with schemas/{}.json: {}", l.version, l.version,
                                fmt::join(problems, "; ")));
    }
}

const Layout& checked_layout(std::string_view version, const Table& table) {
    const auto& l = layout(version);
    check_table(l, table);
    return l;
}

namespace {

// What a file that is not of the wanted layout looks like, for the message.
std::string what_it_is(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char head[512] = {};
    in.read(head, sizeof head);
    const std::string_view text(head, static_cast<std::size_t>(in.gcount()));
    if (text.size() >= 2 && static_cast<unsigned char>(text[0]) == 0x1f && static_cast<unsigned char>(text[1]) == 0x8b) {
        return "gzip";
    }
    if (text.find("<fcd-export") != std::string_view::npos) {
        return "fcd";
    }
    if (text.find("<?xml") != std::string_view::npos || text.find('<') == 0) {
        return "xml";
    }
    return "other";
}

} // namespace

h5::File open_layout(const std::filesystem::path& path, std::string_view version) {
    return open_layout(path, std::span<const std::string_view>(&version, 1));
}

h5::File open_layout(const std::filesystem::path& path, std::span<const std::string_view> versions) {
    const auto name = path.string();
    const auto version = versions.front();
    const auto kind = std::string_view(version).substr(0, version.find("-v"));  // "trace", "dataset"
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw Error(fmt::format("cannot open '{}': no such file", name));
    }
    if (!h5::is_hdf5(path)) {
        const auto what = what_it_is(path);
        if (kind == "trace" && (what == "fcd" || what == "gzip")) {
            throw Error(fmt::format("'{}' is not a trace but {}: make a trace of it first with "
                                    "'davn ingest {} -o TRACE.h5'",
                                    name, what == "fcd" ? "SUMO FCD XML" : "gzip data (compressed FCD?)", name));
        }
        throw Error(fmt::format("cannot read '{}' as a {}: it is not an HDF5 file{}", name, kind,
                                what == "xml" ? " but XML" : ""));
    }
    auto file = h5::File::open(path);
    const auto& root = file.root();
    std::string declared;
    if (root.has_attr("schema_version")) {
        root.read_attr("schema_version", declared);
    }
    if (std::find(versions.begin(), versions.end(), declared) != versions.end()) {
        return file;
    }
    if (declared.empty()) {
        throw Error(fmt::format("cannot read '{}' as a {}: it is HDF5 but declares no davn layout", name, kind));
    }
    if (declared.starts_with("dataset-") && kind == "trace") {
        throw Error(fmt::format("'{}' is a dataset ({}), not a trace: replay takes a trace made by 'davn ingest'",
                                name, declared));
    }
    if (declared.starts_with("trace-") && kind == "dataset") {
        throw Error(fmt::format("'{}' is a trace ({}), not a dataset: make a dataset of it with 'davn replay'", name,
                                declared));
    }
    throw Error(fmt::format("cannot read '{}' as a {}: its layout is {}, this build reads {}", name, kind, declared,
                            fmt::join(versions, ", ")));
}

std::string read_isolated(const std::filesystem::path& file, const std::function<std::string()>& work) {
    ExitStatus status;
    // The child's outcome: "0" and what `work` returned, or its exit code and
    // message, each after a newline.
    const auto outcome = run_forked(
        [&] {
            try {
                return "0\n" + work();
            } catch (const std::exception& e) {
                return fmt::format("{}\n{}", exit_code_for(e), e.what());
            }
        },
        status);
    if (!outcome) {
        throw Error(fmt::format("cannot read '{}': the reader ended with {}, as HDF5 does on a file whose "
                                "structure is damaged ('davn validate {}' checks it)",
                                file.string(), status.text(), file.string()));
    }
    const auto nl = outcome->find('\n');
    const auto code = outcome->substr(0, nl), rest = outcome->substr(nl + 1);
    if (code == "0") {
        return rest;
    }
    if (code == "2") {
        throw UsageError(rest);
    }
    throw Error(rest);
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
