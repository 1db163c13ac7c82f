// SPDX-License-Identifier: MIT
#include "pipeline/validate.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "pipeline/config.hpp"
#include "pipeline/dataset.hpp"
#include "pipeline/h5.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace davn::pipeline {

namespace {

// Reports the first failing step and how many fail, for one invariant.
class StepFindings {
public:
    StepFindings(std::vector<Violation>& out, std::string where, std::string rule)
        : m_out(out), m_where(std::move(where)), m_rule(std::move(rule)) {}
    ~StepFindings() {
        if (m_count > 0) {
            m_out.push_back({m_where, fmt::format("{} at step {}{}: {}", m_rule, m_first,
                                                  m_count > 1 ? fmt::format(" ({} steps in all)", m_count) : "",
                                                  m_detail)});
        }
    }
    StepFindings(const StepFindings&) = delete;
    StepFindings& operator=(const StepFindings&) = delete;
    void note(std::size_t step, std::string detail) {
        if (m_count++ == 0) {
            m_first = step;
            m_detail = std::move(detail);
        }
    }

private:
    std::vector<Violation>& m_out;
    std::string m_where, m_rule, m_detail;
    std::size_t m_first = 0, m_count = 0;
};

void check_dataset_invariants(const h5::File& file, std::vector<Violation>& out) {
    const auto& root = file.root();
    const auto config_text = root.attr_string("config");
    if (sha256_hex(config_text) != root.attr_string("config_sha256")) {
        out.push_back({"/@config_sha256", "does not match the config attribute"});
    }
    Config config;
    try {
        config = parse_config(config_text, "the config attribute");
    } catch (const Error& e) {
        out.push_back({"/@config", e.what()});
        return;
    }
    const auto obs = root.open_dataset("/observations");
    const auto d = obs.dims();
    if (d.size() != 3 || d[2] != feature_count) {
        return;  // reported by the layout check
    }
    const auto names = obs.attr_strings("features");
    const auto expected = feature_names();
    if (!std::equal(names.begin(), names.end(), expected.begin(), expected.end())) {
        out.push_back({"/observations@features", fmt::format("is [{}], expected [{}]", fmt::join(names, ", "),
                                                             fmt::join(expected, ", "))});
        return;
    }
    if (root.open_dataset("/feature").read_strings() != names) {
        out.push_back({"/feature", "differs from /observations@features"});
    }
    const auto T = d[0];
    const auto U = d[1];
    if (static_cast<std::int64_t>(U) != root.attr_int("uav_count")) {
        out.push_back({"/@uav_count", fmt::format("is {}, /observations has {} UAVs", root.attr_int("uav_count"), U)});
    }
    const auto o = obs.read<double>();
    const auto vehicles = root.open_dataset("/details/vehicles").read<std::int32_t>();
    const auto uncovered = root.open_dataset("/details/uncovered_vehicles").read<std::int32_t>();
    const auto in_range = root.open_dataset("/details/vehicles_in_range").read<std::int32_t>();
    if (vehicles.size() != T || uncovered.size() != T || in_range.size() != T * U) {
        return;  // shapes reported by the layout check
    }
    const auto& tp = config.params.trajectory;
    auto at = [&](std::size_t t, std::size_t i, std::size_t f) { return o[(t * U + i) * feature_count + f]; };
    StepFindings z_bad(out, "/observations", fmt::format("z outside [{}, {}]", tp.z_min_m, tp.z_max_m));
    StepFindings heading_bad(out, "/observations", "heading not in {-1, 0, 1}");
    StepFindings count_bad(out, "/observations", "vehicles not a non-negative whole number");
    StepFindings xy_bad(out, "/observations", "x or y not finite");
    StepFindings mean_bad(out, "/observations", "mean_delay is NaN where vehicles > 0, or a number where vehicles = 0");
    StepFindings sum_bad(out, "/details/uncovered_vehicles", "served vehicles plus uncovered differ from the step's vehicles");
    StepFindings range_bad(out, "/details/vehicles_in_range", "fewer vehicles in range than served");
    for (std::size_t t = 0; t < T; ++t) {
        long long served = 0;
        for (std::size_t i = 0; i < U; ++i) {
            const double z = at(t, i, 2);
            const double h = at(t, i, 3);
            const double v = at(t, i, 4);
            // Heights are z0 + k dz; allow for the rounding of that product.
            if (!(z >= tp.z_min_m - 1e-9 && z <= tp.z_max_m + 1e-9)) z_bad.note(t, fmt::format("UAV {} z = {}", i + 1, z));
            if (h != -1 && h != 0 && h != 1) heading_bad.note(t, fmt::format("UAV {} heading = {}", i + 1, h));
            if (!(v >= 0) || v != std::floor(v)) count_bad.note(t, fmt::format("UAV {} vehicles = {}", i + 1, v));
            if (!std::isfinite(at(t, i, 0)) || !std::isfinite(at(t, i, 1))) xy_bad.note(t, fmt::format("UAV {}", i + 1));
            if ((v == 0) != std::isnan(at(t, i, 5))) {
                mean_bad.note(t, fmt::format("UAV {} vehicles = {}, mean_delay = {}", i + 1, v, at(t, i, 5)));
            }
            if (in_range[t * U + i] < v) {
                range_bad.note(t, fmt::format("UAV {}: {} in range, {} served", i + 1, in_range[t * U + i], v));
            }
            served += static_cast<long long>(v);
        }
        if (served + uncovered[t] != vehicles[t]) {
            sum_bad.note(t, fmt::format("{} served + {} uncovered != {}", served, uncovered[t], vehicles[t]));
        }
    }
}

void check_trace_invariants(const h5::File& file, std::vector<Violation>& out) {
    const auto& root = file.root();
    if (!root.exists("/steps/offset") || !root.exists("/records/vehicle")) {
        return;
    }
    const auto offset = root.open_dataset("/steps/offset").read<std::uint64_t>();
    const auto records = root.open_dataset("/records/vehicle").size();
    if (offset.empty() || offset.front() != 0) {
        out.push_back({"/steps/offset", "does not start at 0"});
    } else if (offset.back() != records) {
        out.push_back({"/steps/offset", fmt::format("ends at {}, but /records has {} rows", offset.back(), records)});
    }
}

std::vector<std::string> provenance_attributes(const h5::File& file) {
    try {
        return schema(file.root().attr_string("schema_version")).provenance_attributes;
    } catch (const Error&) {
        return {};
    }
}

} // namespace

ValidationReport validate_file(const std::filesystem::path& path) {
    const auto file = h5::File::open(path);
    ValidationReport r;
    r.violations = check_against_schema(file);
    if (file.root().has_attr("schema_version")) {
        try {
            r.schema_version = file.root().attr_string("schema_version");
        } catch (const Error&) {
        }
    }
    // The invariants read what the layout check has vouched for.
    if (r.violations.empty()) {
        try {
            if (r.schema_version.starts_with("dataset-")) {
                check_dataset_invariants(file, r.violations);
            } else if (r.schema_version.starts_with("trace-")) {
                check_trace_invariants(file, r.violations);
            }
        } catch (const Error& e) {
            r.violations.push_back({"/", e.what()});
        }
    }
    try {
        r.content_hash = h5::content_hash(file, provenance_attributes(file));
    } catch (const Error& e) {
        r.violations.push_back({"/", fmt::format("cannot read all content: {}", e.what())});
    }
    return r;
}

std::string canonical_hash(const std::filesystem::path& path) {
    const auto file = h5::File::open(path);
    return h5::content_hash(file, provenance_attributes(file));
}

std::string inspect_file(const std::filesystem::path& path) {
    const auto file = h5::File::open(path);
    const auto& root = file.root();
    std::string out = fmt::format("{}\n", path.filename().string());
    out += "attributes:\n";
    for (const auto& name : root.attr_names()) {
        const auto v = root.attr(name);
        std::string text;
        if (v.type == h5::Type::string) {
            text = v.strings.size() == 1 && v.dims.empty() ? v.strings.front() : fmt::format("[{}]", fmt::join(v.strings, "; "));
            if (text.find('\n') != std::string::npos) {
                text = fmt::format("({} lines of text)", std::count(text.begin(), text.end(), '\n'));
            }
        } else if (v.numbers.size() == 1) {
            text = fmt::format("{}", v.numbers.front());
        } else {
            text = fmt::format("[{}]", fmt::join(v.numbers, ", "));
        }
        out += fmt::format("  {} = {}\n", name, text);
    }
    out += "datasets:\n";
    for (const auto& p : h5::dataset_paths(root)) {
        const auto ds = root.open_dataset(p);
        out += fmt::format("  {:<34} {:<8} {}\n", p, h5::type_name(ds.type()), fmt::join(ds.dims(), " x "));
    }
    if (root.exists("/observations")) {
        const auto obs = root.open_dataset("/observations");
        const auto d = obs.dims();
        const auto names = obs.attr_strings("features");
        const auto units = obs.attr_strings("units");
        const auto o = obs.read<double>();
        out += fmt::format("observations: {} steps x {} UAVs (NaN entries left out)\n", d[0], d[1]);
        out += fmt::format("  {:<4} {:<20} {:>14} {:>14} {:>14} {:>8}\n", "uav", "feature", "min", "mean", "max", "NaN");
        for (std::size_t i = 0; i < d[1]; ++i) {
            for (std::size_t f = 0; f < d[2]; ++f) {
                double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
                std::size_t n = 0, nan = 0;
                for (std::size_t t = 0; t < d[0]; ++t) {
                    const double v = o[(t * d[1] + i) * d[2] + f];
                    if (std::isnan(v)) {
                        ++nan;
                        continue;
                    }
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                    sum += v;
                    ++n;
                }
                out += fmt::format("  {:<4} {:<20} {:>14.6g} {:>14.6g} {:>14.6g} {:>8}\n", i + 1,
                                   fmt::format("{} [{}]", names[f], f < units.size() ? units[f] : "?"),
                                   n ? lo : NAN, n ? sum / static_cast<double>(n) : NAN, n ? hi : NAN, nan);
            }
        }
        const auto c = root.open_dataset("/collisions").read<std::int32_t>();
        long long total = 0;
        for (auto v : c) total += v;
        out += fmt::format("collisions: {} events over {} steps\n", total, c.size());
    }
    return out;
}

} // namespace davn::pipeline
