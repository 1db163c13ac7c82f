// SPDX-License-Identifier: MIT
#include "pipeline/trace_dump.hpp"

#include "common/sha256.hpp"
#include "pipeline/h5.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace davn::pipeline {

namespace {

std::string num(double v) { return fmt::format("{}", v); }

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

void attributes(std::string& out, const h5::Object& obj, const std::string& path) {
    for (const auto& name : obj.attr_names()) {
        if (name == "DIMENSION_LIST" || name == "REFERENCE_LIST") continue;
        const auto v = obj.attr(name);
        std::string text;
        if (path == "/" && (name == "davn_version" || name == "davn_commit")) {
            text = "<build>";
        } else if (v.type == h5::Type::string) {
            std::vector<std::string> q;
            for (const auto& s : v.strings) q.push_back(quoted(s));
            text = v.dims.empty() ? q.at(0) : fmt::format("[{}]", fmt::join(q, ", "));
        } else if (v.type == h5::Type::float64 || v.type == h5::Type::float32) {
            std::vector<std::string> q;
            for (const auto d : v.numbers) q.push_back(num(d));
            text = v.dims.empty() ? q.at(0) : fmt::format("[{}]", fmt::join(q, ", "));
        } else {
            text = v.dims.empty() ? fmt::format("{}", v.integers.at(0)) : fmt::format("[{}]", fmt::join(v.integers, ", "));
        }
        out += fmt::format("  @{} {} = {}\n", name, h5::type_name(v.type), text);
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
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
        std::size_t nans = 0;
        for (const auto& x : v) {
            const auto d = static_cast<double>(x);
            if (std::isnan(d)) {
                ++nans;
                continue;
            }
            lo = std::min(lo, d);
            hi = std::max(hi, d);
            sum += d;
        }
        out += fmt::format("  count {} nan {} min {} max {} sum {}\n", v.size(), nans, num(lo), num(hi), num(sum));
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

void group(std::string& out, const h5::Group& g, const std::string& path, std::size_t full_limit) {
    for (const auto& m : g.members()) {
        const auto p = (path == "/" ? "/" : path + "/") + m.name;
        if (m.is_group) {
            const auto child = g.open_group(m.name);
            out += fmt::format("group {}\n", p);
            attributes(out, child, p);
            group(out, child, p, full_limit);
        } else {
            dataset(out, g.open_dataset(m.name), p, full_limit);
        }
    }
}

} // namespace

std::string dump_h5(const std::filesystem::path& path, std::size_t full_limit) {
    const auto file = h5::File::open(path);
    std::string out = "group /\n";
    attributes(out, file.root(), "/");
    group(out, file.root(), "/", full_limit);
    return out;
}

} // namespace davn::pipeline
