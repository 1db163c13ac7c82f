// SPDX-License-Identifier: MIT
// The layout model: schemas/*.json parsed once, and the C++ tables checked
// against it.
#include "formats/layout.hpp"

#include "common/error.hpp"
#include "schemas/embedded.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>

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
    a.allowed = j.value("allowed", std::vector<std::string>{});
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
                ds.checks.offsets_into = str(c, "offsets_into");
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

std::string parent_group(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_name(const std::string& path) { return path.substr(path.rfind('/') + 1); }

} // namespace

bool DatasetSpec::is_dimension() const { return dims.size() == 1 && dims[0] == base_name(path); }

std::string DatasetSpec::scale_path(const std::string& dim) const {
    const auto g = parent_group(path);
    return (g == "/" ? "" : g) + "/" + dim;
}

std::vector<std::int8_t> DatasetSpec::flag_values() const {
    std::vector<std::int8_t> v(flags.size());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<std::int8_t>(k);
    return v;
}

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
    if (spec.dimension_only && (dims.size() != 1 || !spec.is_dimension())) {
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
        const auto values = spec.flag_values();
        ds.set_attr("flag_values", std::span<const std::int8_t>(values));
        ds.set_attr("flag_meanings", fmt::format("{}", fmt::join(spec.flags, " ")));
    }
    return ds;
}

void attach_dimensions(h5::Group& root, const Layout& layout) {
    for (const auto& spec : layout.datasets) {
        if (!spec.is_dimension() || !root.exists(spec.path)) continue;
        auto ds = root.open_dataset(spec.path);
        if (!ds.is_scale()) ds.make_scale(spec.dims[0]);
    }
    for (const auto& spec : layout.datasets) {
        if (spec.dims.empty() || spec.is_dimension() || !root.exists(spec.path)) continue;
        auto ds = root.open_dataset(spec.path);
        for (std::size_t i = 0; i < spec.dims.size(); ++i) {
            ds.attach_scale(root.open_dataset(spec.scale_path(spec.dims[i])), static_cast<unsigned>(i));
        }
    }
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

} // namespace davn::formats
