// SPDX-License-Identifier: MIT
#include "formats/dump.hpp"

#include "common/sha256.hpp"
#include "formats/dataset.hpp"
#include "formats/h5.hpp"
#include "formats/hash.hpp"
#include "formats/trace.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace davn::formats {

namespace {

std::string num(double v) { return fmt::format("{}", v); }

// Count, NaN count, min, max and sum of numbers, NaN left out of the rest.
struct Stats {
    std::size_t n = 0, nan = 0;
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity(), sum = 0.0;
    void add(double v) {
        if (std::isnan(v)) {
            ++nan;
            return;
        }
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
        ++n;
    }
};

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + "\"";
}

std::string shape(const std::vector<std::uint64_t>& dims) {
    return dims.empty() ? std::string("scalar") : fmt::format("{}", fmt::join(dims, "x"));
}

// An attribute's value as text: strings quoted (dump) or as they are
// (inspect, which summarises multi-line text), lists in brackets.
std::string value_text(const h5::AttributeValue& v, bool quote) {
    std::vector<std::string> items;
    if (v.type == h5::Type::string) {
        for (const auto& s : v.strings) {
            if (quote) {
                items.push_back(quoted(s));
            } else if (s.find('\n') != std::string::npos) {
                items.push_back(fmt::format("({} lines of text)", std::count(s.begin(), s.end(), '\n')));
            } else {
                items.push_back(s);
            }
        }
    } else if (v.type == h5::Type::float64 || v.type == h5::Type::float32) {
        for (const auto d : v.numbers) items.push_back(num(d));
    } else {
        for (const auto i : v.integers) items.push_back(fmt::format("{}", i));
    }
    if (v.dims.empty() && items.size() == 1) {
        return items.front();
    }
    return fmt::format("[{}]", fmt::join(items, v.type == h5::Type::string && !quote ? "; " : ", "));
}

bool is_scale_bookkeeping(const std::string& name) { return name == "DIMENSION_LIST" || name == "REFERENCE_LIST"; }

void attributes(std::string& out, const h5::Object& obj, const std::string& path) {
    for (const auto& name : obj.attr_names()) {
        if (is_scale_bookkeeping(name)) continue;
        const auto v = obj.attr(name);
        // The build, and the digest that covers it.
        const bool build = path == "/" && (name == "davn_version" || name == "davn_commit" ||
                                           name == formats::provenance_hash_attribute);
        out += fmt::format("  @{} {} = {}\n", name, h5::type_name(v.type), build ? "<build>" : value_text(v, true));
    }
}

template <typename T> void values(std::string& out, const std::vector<T>& v, std::size_t full_limit) {
    auto show = [](const T& x) {
        if constexpr (std::is_same_v<T, std::string>) return quoted(x);
        else if constexpr (std::is_floating_point_v<T>) return num(x);
        else return fmt::format("{}", x);
    };
    const std::size_t n = v.size() <= full_limit ? v.size() : std::min<std::size_t>(v.size(), 10);
    std::vector<std::string> q;
    for (std::size_t i = 0; i < n; ++i) q.push_back(show(v[i]));
    if (v.size() <= full_limit) {
        out += fmt::format("  values [{}]\n", fmt::join(q, ", "));
        return;
    }
    if constexpr (!std::is_same_v<T, std::string>) {
        Stats st;
        for (const auto& x : v) st.add(static_cast<double>(x));
        out += fmt::format("  count {} nan {} min {} max {} sum {}\n", v.size(), st.nan, num(st.lo), num(st.hi),
                           num(st.sum));
    } else {
        out += fmt::format("  count {}\n", v.size());
    }
    out += fmt::format("  first [{}, ...]\n", fmt::join(q, ", "));
}

void dataset(std::string& out, const h5::Dataset& ds, const std::string& path, std::size_t full_limit) {
    const auto t = ds.type();
    out += fmt::format("dataset {} {} {}\n", path, h5::type_name(t), shape(ds.dims()));
    attributes(out, ds, path);
    const auto bytes = ds.read_bytes();
    Sha256 h;
    h.update(std::span(bytes));
    out += fmt::format("  sha256 {}\n", h.hex_digest());
    switch (t) {
    case h5::Type::string: values(out, ds.read_strings(), full_limit); break;
    case h5::Type::float64:
    case h5::Type::float32: values(out, ds.read<double>(), full_limit); break;
    case h5::Type::uint64: values(out, ds.read<std::uint64_t>(), full_limit); break;
    case h5::Type::uint8:
    case h5::Type::boolean: {
        const auto v = ds.read<std::uint8_t>();
        values(out, std::vector<int>(v.begin(), v.end()), full_limit);
        break;
    }
    default: values(out, ds.read<std::int64_t>(), full_limit); break;
    }
}

// The road of a trace (D31), in a line or two.
std::string road_text(const std::filesystem::path& path) {
    const TraceReader reader(path);
    const auto road = reader.road();
    if (!road) return fmt::format("road: none ({} carries no road)\n", reader.info().schema_version);
    std::set<std::string> edges;
    std::size_t points = 0;
    for (const auto& l : road->lanes) {
        edges.insert(l.edge);
        points += l.x_m.size();
    }
    const auto& a = road->area;
    const bool network = road->area_source == davn::Road::AreaSource::network;
    return fmt::format("road: {} lanes on {} edges, {} shape points\n"
                       "  area x {} to {} m, y {} to {} m ({})\n",
                       road->lanes.size(), edges.size(), points, num(a.x_min_m), num(a.x_max_m), num(a.y_min_m),
                       num(a.y_max_m),
                       network ? "source network: its convBoundary" : "source vehicles: their extent, no network given");
}

} // namespace

std::string dump_h5(const std::filesystem::path& path, std::size_t full_limit) {
    const auto file = h5::File::open(path);
    std::string out = "group /\n";
    attributes(out, file.root(), "/");
    h5::visit(
        file.root(),
        [&](const std::string& p, const h5::Group& g) {
            out += fmt::format("group {}\n", p);
            attributes(out, g, p);
        },
        [&](const std::string& p, const h5::Dataset& ds) { dataset(out, ds, p, full_limit); });
    return out;
}

std::string inspect_text(const std::filesystem::path& path) {
    const auto file = h5::File::open(path);
    const auto& root = file.root();
    std::string out = fmt::format("{}\n", path.filename().string());
    out += "attributes:\n";
    for (const auto& name : root.attr_names()) {
        out += fmt::format("  {} = {}\n", name, value_text(root.attr(name), false));
    }
    out += "datasets:\n";
    h5::visit(
        root, [](const std::string&, const h5::Group&) {},
        [&](const std::string& p, const h5::Dataset& ds) {
            out += fmt::format("  {:<34} {:<8} {}\n", p, h5::type_name(ds.type()), fmt::join(ds.dims(), " x "));
        });
    const auto version = root.has_attr("schema_version") ? root.attr_string("schema_version") : std::string();
    if (is_trace_layout(version)) return out + road_text(path);
    if (!version.starts_with("dataset-")) return out;
    const DatasetReader reader(path);
    const auto c = reader.read();
    const auto T = reader.steps();
    const auto U = static_cast<std::size_t>(reader.info().uav_count);
    const auto names = feature_names();
    const auto units = root.open_dataset("/observations").attr_strings("units");
    out += fmt::format("observations: {} steps x {} UAVs (NaN entries left out)\n", T, U);
    out += fmt::format("  {:<4} {:<20} {:>14} {:>14} {:>14} {:>8}\n", "uav", "feature", "min", "mean", "max", "NaN");
    for (std::size_t i = 0; i < U; ++i) {
        for (std::size_t f = 0; f < feature_count; ++f) {
            Stats st;
            for (std::size_t t = 0; t < T; ++t) st.add(c.observations[(t * U + i) * feature_count + f]);
            const bool any = st.n > 0;
            out += fmt::format("  {:<4} {:<20} {:>14.6g} {:>14.6g} {:>14.6g} {:>8}\n", i + 1,
                               fmt::format("{} [{}]", names[f], f < units.size() ? units[f] : "?"), any ? st.lo : NAN,
                               any ? st.sum / static_cast<double>(st.n) : NAN, any ? st.hi : NAN, st.nan);
        }
    }
    long long total = 0;
    for (const auto v : c.collisions) total += v;
    out += fmt::format("collisions: {} events over {} steps\n", total, c.collisions.size());
    return out;
}

} // namespace davn::formats
