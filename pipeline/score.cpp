// SPDX-License-Identifier: MIT
#include "pipeline/score.hpp"
#include "pipeline/score_fields.hpp"

#include "common/error.hpp"
#include "common/text.hpp"
#include "formats/dataset.hpp"
#include "models/energy.hpp"
#include "pipeline/config.hpp"
#include "pipeline/isolated.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/sweep.hpp"
#include "pipeline/traffic.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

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

// Where a parameter key stands in score_parameters' order.
std::size_t parameter_rank(const std::string& key) {
    static const auto order = [] {
        std::vector<std::string> keys{"scenario"};
        for (const auto& info : traffic::parameter_infos()) keys.emplace_back(info.index_key);
        for (auto& k : config_keys()) keys.push_back(std::move(k));
        return keys;
    }();
    return static_cast<std::size_t>(std::find(order.begin(), order.end(), key) - order.begin());
}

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

double reward_term(const RewardWeights& w, std::uint32_t served, std::uint32_t vehicles, double mean_energy_j,
                   double reference_energy_j) {
    const double share = vehicles > 0 ? static_cast<double>(served) / static_cast<double>(vehicles) : 0.0;
    return w.coverage * share - w.energy * mean_energy_j / reference_energy_j;
}

const std::string* Score::parameter(std::string_view key) const {
    for (const auto& [k, v] : parameters)
        if (k == key) return &v;
    return nullptr;
}

std::span<const Metric> metrics() {
    static const Metric table[] = {
        {"reward", "reward", 1.0, 4, "1", true, &Score::reward,
         "D30 reward per step, mean over the steps: sum over UAVs of w_coverage * served / vehicles on the road - "
         "w_energy * E_i / E_ref, E_i the UAV's mean_energy (D18), E_ref = P(0) * step"},
        {"coverage", "coverage", 1.0, 4, "1", true, &Score::coverage,
         "vehicles served by some UAV / vehicles on the road, summed over all steps (D8)"},
        {"mean_delay_s", "delay us", 1e6, 3, "s", false, &Score::mean_delay_s,
         "mean request delay over served vehicle-steps (D23)"},
        {"deadline_miss_share", "miss", 1.0, 4, "1", false, &Score::deadline_miss_share,
         "share of served requests over the deadline (D23)"},
        {"energy_j_per_hour_per_uav", "kJ/h/UAV", 1e-3, 1, "J/h", false, &Score::energy_j_per_hour,
         "energy spent per UAV per hour of trace: move + D2D + D2V over its served vehicles (D14-D17), mean over "
         "the UAVs"},
        {"mean_energy_j_per_step", "E J/step", 1.0, 3, "J", false, &Score::mean_energy_j,
         "the observation mean_energy (D18), mean over UAVs and steps"},
        {"mean_risky_time_s", "risky s", 1.0, 3, "s", false, &Score::mean_risky_time_s,
         "mean risky time of served vehicles (D26); null without leader attributes"},
        {"mean_blocking_time_s", "block s", 1.0, 3, "s", false, &Score::mean_blocking_time_s,
         "mean blocking time of served vehicles (D26); null without leader attributes"},
    };
    return table;
}

bool ranks_before(const Metric& metric, double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return !std::isnan(a) && std::isnan(b);
    return metric.higher_is_better ? a > b : a < b;
}

const Metric& find_metric(std::string_view key, std::string_view flag) {
    std::vector<std::string> names;
    for (const auto& m : metrics()) {
        if (m.key == key) return m;
        names.emplace_back(m.key);
    }
    throw UsageError(fmt::format("invalid {} '{}': no such metric{}", flag, key, did_you_mean(key, names)));
}

void ScoreSum::Weighted::add(double value, double served) {
    if (served > 0.0) {
        sum += value * served;
        weight += served;
    }
}

double ScoreSum::Weighted::mean() const { return weight > 0.0 ? sum / weight : nan; }

ScoreSum::ScoreSum(std::size_t uavs, RewardWeights weights, double reference_energy_j)
    : m_weights(weights), m_reference_energy_j(reference_energy_j), m_spent(uavs, 0.0), m_served_by(uavs, 0) {}

void ScoreSum::add_step(std::uint32_t vehicles, std::int64_t collisions) {
    ++m_steps;
    m_step_vehicles = vehicles;
    m_vehicles += vehicles;
    m_collisions += collisions;
}

void ScoreSum::add_uav(std::size_t i, std::uint32_t served, double mean_delay_s, double miss_share, double risky_s,
                       double blocking_s, double mean_energy_j, double spent_j) {
    const double w = served;
    m_served += w;
    m_served_by[i] += served;
    m_delay.add(mean_delay_s, w);
    m_miss.add(miss_share, w);
    m_risky.add(risky_s, w);
    m_blocking.add(blocking_s, w);
    m_mean_energy += mean_energy_j;
    m_spent[i] += spent_j;
    m_reward += reward_term(m_weights, served, m_step_vehicles, mean_energy_j, m_reference_energy_j);
}

void ScoreSum::finish(Score& s, double step_s) const {
    const auto U = m_spent.size();
    s.steps = m_steps;
    s.uavs = U;
    s.duration_s = static_cast<double>(m_steps) * step_s;
    s.weights = m_weights;
    s.collisions = m_collisions;
    s.reward = m_steps > 0 ? m_reward / static_cast<double>(m_steps) : nan;
    s.coverage = m_vehicles > 0.0 ? m_served / m_vehicles : nan;
    s.mean_delay_s = m_delay.mean();
    s.deadline_miss_share = m_miss.mean();
    s.mean_risky_time_s = m_risky.mean();
    s.mean_blocking_time_s = m_blocking.mean();
    double total = 0.0;
    for (const auto e : m_spent) total += e;
    s.energy_j_per_hour = U > 0 && s.duration_s > 0 ? total / static_cast<double>(U) * 3600.0 / s.duration_s : nan;
    s.mean_energy_j = U > 0 && m_steps > 0 ? m_mean_energy / static_cast<double>(U * m_steps) : nan;
    s.idle_uavs = idle_uavs(m_served_by);
}

std::vector<std::pair<std::string, std::string>> score_parameters(const std::optional<traffic::RunInputs>& run,
                                                                  const Config& config, std::string_view config_text) {
    std::vector<std::pair<std::string, std::string>> out;
    if (run) {
        if (!run->scenario_name.empty()) out.emplace_back("scenario", fmt::format("\"{}\"", run->scenario_name));
        for (auto& p : traffic::index_parameters(run->parameters)) out.push_back(std::move(p));
    }
    // The keys the effective config holds (normalised text leaves out those
    // that do not apply), in the config's order, with davn's value text.
    const auto doc = toml::parse(config_text);
    for (const auto& key : config_keys()) {
        if (!doc.at_path(key)) continue;
        if (auto v = value_text(config, key); !v.empty()) out.emplace_back(key, std::move(v));
    }
    return out;
}

Score score_dataset(const std::filesystem::path& path, const RewardWeights& weights) {
    const formats::DatasetReader reader(path);
    const auto& info = reader.info();
    const auto c = reader.read();
    Score s;
    s.dataset = path.string();
    s.trajectory_source = info.trajectory_source;
    s.trace_content_hash = info.trace_content_hash;
    s.traffic = run_inputs(info.traffic, path);
    Config config;
    apply_config_text(config, info.config, path.string());
    s.parameters = score_parameters(s.traffic, config, info.config);
    const auto& p = config.params;
    ScoreSum sum(static_cast<std::size_t>(info.uav_count), weights,
                 models::propulsion_power_w(0.0, p.energy) * info.step_length);
    const auto U = static_cast<std::size_t>(info.uav_count), F = formats::feature_count;
    const auto fv = feature("vehicles"), fd = feature("mean_delay"), fe = feature("mean_energy"),
               fr = feature("mean_risky_time"), fb = feature("mean_blocking_time");
    for (std::size_t t = 0; t < c.time.size(); ++t) {
        sum.add_step(static_cast<std::uint32_t>(c.vehicles[t]), c.collisions[t]);
        for (std::size_t i = 0; i < U; ++i) {
            const auto o = &c.observations[(t * U + i) * F];
            const auto k = t * U + i;
            sum.add_uav(i, static_cast<std::uint32_t>(o[fv]), o[fd], c.deadline_miss_share[k], o[fr], o[fb], o[fe],
                        c.energy_move[k] + c.energy_d2d[k] + c.energy_d2v_sum[k]);
        }
    }
    sum.finish(s, info.step_length);
    return s;
}

std::vector<Score> score_inputs(const std::vector<std::string>& inputs, const std::string& split,
                                const RewardWeights& weights) {
    namespace fs = std::filesystem;
    std::vector<Score> scores;
    const auto score = [&](const fs::path& file) {
        const auto row = read_isolated_json(file, [&] { return score_row(score_dataset(file, weights)); });
        return score_from_row(row, file);
    };
    // A sweep's folder, or its index.json, stands for its datasets.
    std::vector<fs::path> folders;
    for (const auto& d : inputs) {
        if (fs::is_directory(d)) folders.emplace_back(d);
        else if (fs::path(d).filename() == "index.json") folders.push_back(fs::path(d).parent_path().empty() ? "." : fs::path(d).parent_path());
    }
    if (!split.empty() && folders.size() != inputs.size()) {
        throw UsageError("--split needs sweeps' output folders only: their indexes say which traffic seeds each split "
                         "holds, a dataset file does not");
    }
    for (const auto& d : inputs) {
        const bool folder = fs::is_directory(d) || fs::path(d).filename() == "index.json";
        if (!folder) {
            scores.push_back(score(d));
            continue;
        }
        const fs::path dir = fs::is_directory(d) ? fs::path(d) : fs::path(d).parent_path().empty() ? fs::path(".") : fs::path(d).parent_path();
        const auto index = read_sweep_index(dir);
        if (!split.empty()) {
            std::vector<std::string> names;
            for (const auto& [name, seeds] : index.split) names.push_back(name);
            if (names.empty()) {
                throw UsageError(fmt::format("invalid --split '{}': sweep '{}' in {} declares no [split]", split,
                                             index.sweep, dir.string()));
            }
            if (std::find(names.begin(), names.end(), split) == names.end()) {
                throw UsageError(fmt::format("invalid --split '{}': sweep '{}' has the splits {}{}", split, index.sweep,
                                             quoted_choices(names), did_you_mean(split, names)));
            }
        }
        if (index.datasets.empty()) {
            throw Error(fmt::format("nothing to score in {}: its index lists no dataset", (dir / "index.json").string()));
        }
        for (const auto& e : index.datasets) {
            if (!split.empty() && e.split != split) continue;
            auto s = score(dir / e.dataset);
            // Relative to the folder; with several folders, their datasets apart.
            s.dataset = (folders.size() > 1 ? dir / e.dataset : e.dataset).lexically_normal().string();
            s.trace = e.trace.stem().string();
            s.split = e.split;
            scores.push_back(std::move(s));
        }
    }
    if (scores.empty()) throw UsageError(fmt::format("no dataset of split '{}' to score", split));
    return scores;
}

std::vector<ScoreField> score_fields() {
    // clang-format off
    std::vector<ScoreField> out{
        {"dataset", ScoreKind::text, "", "the dataset's path (relative to its sweep's folder; in a release, its name in data/datasets/)"},
        {"trace", ScoreKind::text, "", "the trace's file name without .h5 when a sweep's index names it; null otherwise"},
        {"split", ScoreKind::text, "", "the dataset's split in its sweep (train, val, test); null where the sweep declares none"},
        {"trajectory_source", ScoreKind::text, "",
         "where the UAVs' positions came from: 'policy NAME', or 'file NAME SHA256' for a trajectory file"},
        {"trace_content_hash", ScoreKind::text, "", "content hash of the trace the dataset was replayed from"},
        {"traffic", ScoreKind::parameters, "", "the traffic parameters of the SUMO run that made the trace"},
        {"parameters", ScoreKind::object, "",
         "every parameter of the placement: the run's by index key, then every key of the effective config"},
        {"steps", ScoreKind::integer, "1", "steps replayed"},
        {"uavs", ScoreKind::integer, "1", "UAVs placed"},
        {"duration_s", ScoreKind::number, "s", "time replayed: steps times the step length"},
        {"reward_weights", ScoreKind::object, "", "the weights of the reward's coverage and energy terms (D30)"},
    };
    // clang-format on
    for (const auto& m : metrics()) out.push_back({m.key, ScoreKind::number, m.unit, m.description});
    out.push_back({"collisions", ScoreKind::integer, "1", "collision events in the trace (D3)"});
    out.push_back({"idle_uavs", ScoreKind::integers, "1", "the UAVs (1..U, as /uav) that served no vehicle at any step"});
    return out;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json reward_weights_json(const RewardWeights& w) { return {{"coverage", w.coverage}, {"energy", w.energy}}; }

void add_metric_intervals(nlohmann::json& row, std::span<const MeanInterval> per_metric) {
    for (std::size_t m = 0; m < metrics().size(); ++m) {
        const auto& v = per_metric[m];
        row[std::string(metrics()[m].key)] = {
            {"mean", number_or_null(v.mean)}, {"low", number_or_null(v.low())}, {"high", number_or_null(v.high())}};
    }
}

nlohmann::json score_row(const Score& s) {
    nlohmann::json r;
    r["dataset"] = s.dataset;
    r["trace"] = s.trace.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.trace);
    r["split"] = s.split ? nlohmann::json(*s.split) : nlohmann::json(nullptr);
    r["trajectory_source"] = s.trajectory_source;
    r["trace_content_hash"] = s.trace_content_hash;
    r["traffic"] = s.traffic ? traffic::parameters_json(s.traffic->parameters) : nlohmann::json(nullptr);
    r["parameters"] = parameters_json(s.parameters);
    r["steps"] = s.steps;
    r["uavs"] = s.uavs;
    r["duration_s"] = s.duration_s;
    r["reward_weights"] = reward_weights_json(s.weights);
    for (const auto& m : metrics()) r[std::string(m.key)] = number_or_null(s.*m.member);
    r["collisions"] = s.collisions;
    r["idle_uavs"] = s.idle_uavs;
    return r;
}

Score score_from_row(const nlohmann::json& r, const std::filesystem::path& file) {
    try {
        Score s;
        s.dataset = r.at("dataset").get<std::string>();
        if (!r.at("trace").is_null()) s.trace = r.at("trace").get<std::string>();
        if (!r.at("split").is_null()) s.split = r.at("split").get<std::string>();
        s.trajectory_source = r.at("trajectory_source").get<std::string>();
        s.trace_content_hash = r.at("trace_content_hash").get<std::string>();
        if (!r.at("traffic").is_null()) {
            traffic::RunInputs in;
            in.parameters = traffic::parameters_from_json(r.at("traffic"));
            s.traffic = in;
        }
        for (const auto& [k, v] : r.at("parameters").items()) s.parameters.emplace_back(k, parameter_text(v));
        // JSON objects are unordered: back to score_parameters' order.
        std::stable_sort(s.parameters.begin(), s.parameters.end(),
                         [](const auto& a, const auto& b) { return parameter_rank(a.first) < parameter_rank(b.first); });
        s.steps = r.at("steps").get<std::uint64_t>();
        s.uavs = r.at("uavs").get<std::size_t>();
        s.duration_s = r.at("duration_s").get<double>();
        s.weights.coverage = r.at("reward_weights").at("coverage").get<double>();
        s.weights.energy = r.at("reward_weights").at("energy").get<double>();
        for (const auto& m : metrics()) {
            const auto& v = r.at(std::string(m.key));
            s.*m.member = v.is_null() ? nan : v.get<double>();
        }
        s.collisions = r.at("collisions").get<std::int64_t>();
        s.idle_uavs = r.at("idle_uavs").get<std::vector<std::size_t>>();
        return s;
    } catch (const nlohmann::json::exception& e) {
        throw Error(fmt::format("cannot read the score of '{}': {}", file.string(), lower_first(e.what())));
    }
}

} // namespace davn::pipeline
