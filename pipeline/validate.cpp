// SPDX-License-Identifier: MIT
#include "pipeline/validate.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "formats/dataset.hpp"
#include "formats/trace.hpp"
#include "formats/validate.hpp"
#include "pipeline/config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace davn::pipeline {

namespace {

// Collects, for each invariant, the first failing step and how many fail;
// report() adds one violation per invariant that failed.
class StepFindings {
public:
    void note(const std::string& where, const std::string& rule, std::size_t step, std::string detail) {
        auto& f = m_found[{where, rule}];
        if (f.count++ == 0) {
            f.first = step;
            f.detail = std::move(detail);
        }
    }
    void report(std::vector<Violation>& out) const {
        for (const auto& [key, f] : m_found) {
            out.push_back({key.first, fmt::format("{} at step {}{}: {}", key.second, f.first,
                                                  f.count > 1 ? fmt::format(" ({} steps in all)", f.count) : "",
                                                  f.detail)});
        }
    }

private:
    struct Finding {
        std::size_t first = 0, count = 0;
        std::string detail;
    };
    std::map<std::pair<std::string, std::string>, Finding> m_found;  // by (where, rule)
};

void check_dataset_invariants(const std::filesystem::path& path, std::vector<Violation>& out) {
    const formats::DatasetReader reader(path);
    const auto& info = reader.info();
    if (sha256_hex(info.config) != info.config_sha256) {
        out.push_back({"/@config_sha256", "does not match the config attribute"});
    }
    Config config;
    try {
        config = parse_config(info.config, "the config attribute");
    } catch (const Error& e) {
        out.push_back({"/@config", e.what()});
        return;
    }
    const auto c = reader.read();
    const auto names = reader.observation_features();
    const auto expected = formats::feature_names();
    if (!std::equal(names.begin(), names.end(), expected.begin(), expected.end())) {
        out.push_back({"/observations@features", fmt::format("is [{}], expected [{}]", fmt::join(names, ", "),
                                                             fmt::join(expected, ", "))});
        return;
    }
    if (c.feature != names) {
        out.push_back({"/feature", "differs from /observations@features"});
    }
    const auto T = c.time.size();
    const auto U = static_cast<std::size_t>(info.uav_count);
    const auto F = formats::feature_count;
    if (c.observations.size() != T * U * F) {
        out.push_back({"/@uav_count", fmt::format("is {}, /observations has {} values for {} steps", info.uav_count,
                                                  c.observations.size(), T)});
        return;
    }
    const auto& tp = config.params.trajectory;
    auto at = [&](std::size_t t, std::size_t i, std::size_t f) { return c.observations[(t * U + i) * F + f]; };
    // The policies keep the heights within the config's bounds; a
    // trajectory file only above the ground (D28).
    const bool from_file = info.trajectory_source.starts_with("file ");
    const auto z_rule = from_file ? std::string("z not above 0") : fmt::format("z outside [{}, {}]", tp.z_min_m, tp.z_max_m);
    StepFindings found;
    for (std::size_t t = 0; t < T; ++t) {
        long long served = 0;
        for (std::size_t i = 0; i < U; ++i) {
            const double z = at(t, i, 2);
            const double h = at(t, i, 3);
            const double v = at(t, i, 4);
            // Heights are z0 + k dz; allow for the rounding of that product.
            const bool z_ok = from_file ? z > 0.0 : z >= tp.z_min_m - 1e-9 && z <= tp.z_max_m + 1e-9;
            if (!z_ok)
                found.note("/observations", z_rule, t, fmt::format("UAV {} z = {}", i + 1, z));
            if (h != -1 && h != 0 && h != 1)
                found.note("/observations", "heading not in {-1, 0, 1}", t, fmt::format("UAV {} heading = {}", i + 1, h));
            if (!(v >= 0) || v != std::floor(v))
                found.note("/observations", "vehicles not a non-negative whole number", t,
                           fmt::format("UAV {} vehicles = {}", i + 1, v));
            if (!std::isfinite(at(t, i, 0)) || !std::isfinite(at(t, i, 1)))
                found.note("/observations", "x or y not finite", t, fmt::format("UAV {}", i + 1));
            if ((v == 0) != std::isnan(at(t, i, 5))) {
                found.note("/observations", "mean_delay is NaN where vehicles > 0, or a number where vehicles = 0", t,
                           fmt::format("UAV {} vehicles = {}, mean_delay = {}", i + 1, v, at(t, i, 5)));
            }
            if (c.vehicles_in_range[t * U + i] < v) {
                found.note("/details/vehicles_in_range", "fewer vehicles in range than served", t,
                           fmt::format("UAV {}: {} in range, {} served", i + 1, c.vehicles_in_range[t * U + i], v));
            }
            served += static_cast<long long>(v);
        }
        if (served + c.uncovered_vehicles[t] != c.vehicles[t]) {
            found.note("/details/uncovered_vehicles", "served vehicles plus uncovered differ from the step's vehicles",
                       t, fmt::format("{} served + {} uncovered != {}", served, c.uncovered_vehicles[t], c.vehicles[t]));
        }
    }
    found.report(out);
}

void check_trace_invariants(const std::filesystem::path& path, std::vector<Violation>& out) {
    try {
        // Checks that the offsets and records agree, and that the road holds
        // together (each lane two points or more, the area's minimum below
        // its maximum); its messages name the dataset.
        const formats::TraceReader reader(path);
    } catch (const Error& e) {
        const std::string what = e.what();
        out.push_back({what.find("/road/") != std::string::npos ? "/road" : "/steps/offset", what});
    }
}

} // namespace

ValidationReport validate_file(const std::filesystem::path& path, bool quick) {
    auto check = formats::check_file(path, !quick);
    ValidationReport r{check.schema_version, std::move(check.violations), std::move(check.content_hash)};
    // The invariants read what the layout check has vouched for.
    if (r.violations.empty() && !quick) {
        try {
            if (formats::is_dataset_layout(r.schema_version)) {
                check_dataset_invariants(path, r.violations);
            } else if (formats::is_trace_layout(r.schema_version)) {
                check_trace_invariants(path, r.violations);
            }
        } catch (const Error& e) {
            r.violations.push_back({"/", e.what()});
        }
    }
    return r;
}

} // namespace davn::pipeline
