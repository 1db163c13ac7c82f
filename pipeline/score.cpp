// SPDX-License-Identifier: MIT
#include "pipeline/score.hpp"

#include "common/error.hpp"
#include "common/text.hpp"
#include "formats/dataset.hpp"
#include "pipeline/traffic.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace davn::pipeline {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Index of a feature in /observations' last axis.
std::size_t feature(const char* name) {
    const auto names = formats::feature_names();
    for (std::size_t f = 0; f < names.size(); ++f) {
        if (names[f] == name) return f;
    }
    return names.size();
}

// A mean over served vehicle-steps, each UAV-step weighted by its vehicles.
struct Weighted {
    double sum = 0.0, weight = 0.0;
    void add(double value, double served) {
        if (served > 0.0) {
            sum += value * served;
            weight += served;
        }
    }
    double mean() const { return weight > 0.0 ? sum / weight : nan; }
};

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

} // namespace

std::vector<std::size_t> idle_uavs(std::span<const std::uint64_t> served) {
    std::vector<std::size_t> idle;
    for (std::size_t i = 0; i < served.size(); ++i)
        if (served[i] == 0) idle.push_back(i + 1);
    return idle;
}

std::string idle_uavs_note(std::span<const std::size_t> uavs) {
    std::string list;
    for (std::size_t i = 0; i < uavs.size(); ++i) list += fmt::format("{}{}", i ? ", " : "", uavs[i]);
    return fmt::format("UAV{} {} served no vehicle over the whole replay", uavs.size() == 1 ? "" : "s", list);
}

Score score_dataset(const std::filesystem::path& path) {
    const formats::DatasetReader reader(path);
    const auto& info = reader.info();
    const auto c = reader.read();
    Score s;
    s.dataset = path.filename().string();
    s.trajectory_source = info.trajectory_source;
    s.trace_content_hash = info.trace_content_hash;
    s.traffic = run_inputs(info.traffic, path);
    s.steps = c.time.size();
    s.uavs = static_cast<std::size_t>(info.uav_count);
    s.duration_s = static_cast<double>(s.steps) * info.step_length;
    const auto U = s.uavs, F = formats::feature_count;
    const auto fv = feature("vehicles"), fd = feature("mean_delay"), fe = feature("mean_energy"),
               fr = feature("mean_risky_time"), fb = feature("mean_blocking_time");
    double vehicles = 0.0, served = 0.0, mean_energy = 0.0;
    Weighted delay, miss, risky, blocking;
    std::vector<double> spent(U, 0.0);
    std::vector<std::uint64_t> served_by(U, 0);
    for (std::size_t t = 0; t < s.steps; ++t) {
        vehicles += c.vehicles[t];
        s.collisions += c.collisions[t];
        for (std::size_t i = 0; i < U; ++i) {
            const auto o = &c.observations[(t * U + i) * F];
            const auto k = t * U + i;
            served += o[fv];
            served_by[i] += static_cast<std::uint64_t>(o[fv]);
            delay.add(o[fd], o[fv]);
            miss.add(c.deadline_miss_share[k], o[fv]);
            risky.add(o[fr], o[fv]);
            blocking.add(o[fb], o[fv]);
            mean_energy += o[fe];
            spent[i] += c.energy_move[k] + c.energy_d2d[k] + c.energy_d2v_sum[k];
        }
    }
    s.coverage = vehicles > 0.0 ? served / vehicles : nan;
    s.mean_delay_s = delay.mean();
    s.deadline_miss_share = miss.mean();
    s.mean_risky_time_s = risky.mean();
    s.mean_blocking_time_s = blocking.mean();
    double total = 0.0;
    for (const auto e : spent) total += e;
    s.energy_j_per_hour = U > 0 && s.duration_s > 0 ? total / static_cast<double>(U) * 3600.0 / s.duration_s : nan;
    s.mean_energy_j = U > 0 && s.steps > 0 ? mean_energy / static_cast<double>(U * s.steps) : nan;
    s.idle_uavs = idle_uavs(served_by);
    return s;
}

std::string score_table(std::span<const Score> scores) {
    std::size_t name_width = 7, source_width = 12;
    const auto source_of = [](const Score& s) {
        auto source = s.trajectory_source.substr(0, s.trajectory_source.find(" sha256"));
        return source.starts_with("policy ") ? source.substr(7) : source;
    };
    for (const auto& s : scores) {
        name_width = std::max(name_width, s.dataset.size());
        source_width = std::max(source_width, source_of(s).size());
    }
    std::string out = fmt::format("{:<{}} {:>12} {:>5} {:<{}} {:>8} {:>10} {:>7} {:>10} {:>9} {:>9} {:>6} {:>10}\n",
                                  "dataset", name_width, "demand",
                                  traffic::parameter::seed.heading, "trajectories", source_width, "coverage", "delay us", "miss",
                                  "kJ/h/UAV", "risky s", "block s", "coll.", "trace");
    for (const auto& s : scores) {
        const auto density = s.traffic ? traffic::demand_text(s.traffic->parameters) : "-";
        const auto seed = s.traffic ? traffic::value_text(s.traffic->parameters.seed) : "-";
        out += fmt::format("{:<{}} {:>12} {:>5} {:<{}} {:>8.4f} {:>10.3f} {:>7.4f} {:>10.1f} {:>9.3f} {:>9.3f} {:>6} {:>10}\n",
                           s.dataset, name_width, density, seed, source_of(s), source_width, s.coverage, s.mean_delay_s * 1e6, s.deadline_miss_share,
                           s.energy_j_per_hour / 1e3, s.mean_risky_time_s, s.mean_blocking_time_s, s.collisions,
                           s.trace_content_hash.substr(0, 10));
    }
    for (const auto& s : scores) {
        if (!s.idle_uavs.empty()) out += fmt::format("note: {}: {}\n", s.dataset, idle_uavs_note(s.idle_uavs));
    }
    return out;
}

nlohmann::json score_row(const Score& s) {
    nlohmann::json r;
    r["dataset"] = s.dataset;
    r["trajectory_source"] = s.trajectory_source;
    r["trace_content_hash"] = s.trace_content_hash;
    r["traffic"] = s.traffic ? traffic::parameters_json(s.traffic->parameters) : nlohmann::json(nullptr);
    r["steps"] = s.steps;
    r["uavs"] = s.uavs;
    r["duration_s"] = s.duration_s;
    r["coverage"] = number_or_null(s.coverage);
    r["mean_delay_s"] = number_or_null(s.mean_delay_s);
    r["deadline_miss_share"] = number_or_null(s.deadline_miss_share);
    r["mean_risky_time_s"] = number_or_null(s.mean_risky_time_s);
    r["mean_blocking_time_s"] = number_or_null(s.mean_blocking_time_s);
    r["energy_j_per_hour_per_uav"] = number_or_null(s.energy_j_per_hour);
    r["mean_energy_j_per_step"] = number_or_null(s.mean_energy_j);
    r["collisions"] = s.collisions;
    r["idle_uavs"] = s.idle_uavs;
    return r;
}

std::string score_json(std::span<const Score> scores) {
    auto rows = nlohmann::json::array();
    for (const auto& s : scores) {
        rows.push_back(score_row(s));
    }
    return nlohmann::json({{"scores", rows}}).dump(2) + "\n";
}

Score score_from_row(const nlohmann::json& r, const std::filesystem::path& file) {
    try {
        const auto num = [&](const char* key) { return r.at(key).is_null() ? nan : r.at(key).get<double>(); };
        Score s;
        s.dataset = r.at("dataset").get<std::string>();
        s.trajectory_source = r.at("trajectory_source").get<std::string>();
        s.trace_content_hash = r.at("trace_content_hash").get<std::string>();
        if (!r.at("traffic").is_null()) {
            traffic::RunInputs in;
            in.parameters = traffic::parameters_from_json(r.at("traffic"));
            s.traffic = in;
        }
        s.steps = r.at("steps").get<std::uint64_t>();
        s.uavs = r.at("uavs").get<std::size_t>();
        s.duration_s = r.at("duration_s").get<double>();
        s.coverage = num("coverage");
        s.mean_delay_s = num("mean_delay_s");
        s.deadline_miss_share = num("deadline_miss_share");
        s.mean_risky_time_s = num("mean_risky_time_s");
        s.mean_blocking_time_s = num("mean_blocking_time_s");
        s.energy_j_per_hour = num("energy_j_per_hour_per_uav");
        s.mean_energy_j = num("mean_energy_j_per_step");
        s.collisions = r.at("collisions").get<std::int64_t>();
        s.idle_uavs = r.at("idle_uavs").get<std::vector<std::size_t>>();
        return s;
    } catch (const nlohmann::json::exception& e) {
        throw Error(fmt::format("cannot read the score of '{}': {}", file.string(), lower_first(e.what())));
    }
}

} // namespace davn::pipeline
