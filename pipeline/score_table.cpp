// SPDX-License-Identifier: MIT
#include "pipeline/score_table.hpp"

#include "common/error.hpp"
#include "common/text.hpp"
#include "pipeline/plan.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace davn::pipeline {

namespace {

using json = nlohmann::json;

const std::string traffic_seed(traffic::parameter::seed.index_key);

// Shown in the trajectories column, or one per trace: not columns of their own.
bool trajectory_key(const std::string& key) {
    return key == "trajectory.policy" || key == "trajectory.file" || key == "trajectory.file_sha256";
}

// Outside a group's setting: what differs between the traces of one setting.
bool replicate_key(const std::string& key) {
    return key == traffic_seed || key == "trajectory.file" || key == "trajectory.file_sha256";
}


std::string value_of(const Score& s, const std::string& key) {
    const auto* v = s.parameter(key);
    return v ? parameter_display(*v) : "-";
}

std::string trajectories_of(const Score& s) {
    auto source = s.trajectory_source.substr(0, s.trajectory_source.find(" sha256"));
    return source.starts_with("policy ") ? source.substr(7) : source;
}

std::string demand_of(const Score& s) { return s.traffic ? traffic::demand_text(s.traffic->parameters) : "-"; }
std::string seed_of(const Score& s) { return s.traffic ? traffic::value_text(s.traffic->parameters.seed) : "-"; }

std::string trace_of(const Score& s) { return s.trace.empty() ? s.trace_content_hash.substr(0, 10) : s.trace; }

// The columns people see for the keys: the key's last part where that is
// unique among them, else the whole key.
std::vector<std::string> headings(const std::vector<std::string>& keys) {
    std::vector<std::string> out;
    for (const auto& k : keys) {
        const auto last = k.substr(k.rfind('.') + 1);
        const auto clashes = std::count_if(keys.begin(), keys.end(),
                                           [&](const std::string& o) { return o.substr(o.rfind('.') + 1) == last; });
        out.push_back(clashes > 1 ? k : last);
    }
    return out;
}

// The varying keys a table shows beside the demand, seed and trajectories.
std::vector<std::string> extra_columns(std::span<const Score> scores) {
    std::vector<std::string> out;
    for (const auto& k : varying_parameters(scores)) {
        if (trajectory_key(k) || k == traffic_seed) continue;
        if (!scores.empty() && scores.front().traffic &&
            k == traffic::demand_parameter(scores.front().traffic->parameters.demand).index_key)
            continue;
        out.push_back(k);
    }
    return out;
}

// A parameter key named on the command line: the key, or its last part when
// that names one key.
std::string resolve_key(const std::string& name, const std::vector<std::string>& keys) {
    if (std::find(keys.begin(), keys.end(), name) != keys.end()) return name;
    std::vector<std::string> matches;
    for (const auto& k : keys)
        if (k.substr(k.rfind('.') + 1) == name) matches.push_back(k);
    if (matches.size() == 1) return matches.front();
    if (matches.size() > 1) {
        throw UsageError(fmt::format("invalid --by '{}': it names {}; give the whole key", name,
                                     quoted_choices(matches)));
    }
    std::vector<std::string> names = keys;
    for (const auto& k : keys) names.push_back(k.substr(k.rfind('.') + 1));
    throw UsageError(fmt::format("invalid --by '{}': no parameter of these scores is named so{}", name,
                                 did_you_mean(name, names)));
}

std::string csv_field(const std::string& v) {
    if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
    std::string out = "\"";
    for (const char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string csv_line(const std::vector<std::string>& fields) {
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + csv_field(fields[i]);
    return out + "\n";
}

std::string number_csv(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

// Every parameter key of the scores, in their order, each once.
std::vector<std::string> all_keys(std::span<const Score> scores) {
    std::vector<std::string> keys;
    std::set<std::string> seen;
    for (const auto& s : scores)
        for (const auto& [k, v] : s.parameters)
            if (seen.insert(k).second) keys.push_back(k);
    return keys;
}

json weights_json(std::span<const Score> scores) {
    if (scores.empty()) return nullptr;
    return reward_weights_json(scores.front().weights);
}

std::string interval_text(const MeanInterval& m, const Metric& metric) {
    if (!std::isfinite(m.mean)) return "-";
    const double k = metric.table_scale;
    return fmt::format("{:.{}f} ±{:.{}f}", m.mean * k, metric.decimals, m.half_width * k, metric.decimals);
}

} // namespace

std::string parameter_display(const std::string& text) {
    const auto v = parameter_json(text);
    return v.is_string() ? v.get<std::string>() : text;
}

void sort_scores(std::vector<Score>& scores, const Metric& metric) {
    std::stable_sort(scores.begin(), scores.end(), [&](const Score& a, const Score& b) {
        return ranks_before(metric, a.*metric.member, b.*metric.member);
    });
}

std::vector<std::string> varying_parameters(std::span<const Score> scores) {
    std::vector<std::string> out;
    if (scores.empty()) return out;
    // A key some rows lack does not apply to them (a trajectory file flies
    // no seeded policy): it varies where two rows that have it differ.
    for (const auto& k : all_keys(scores)) {
        const std::string* first = nullptr;
        for (const auto& s : scores) {
            const auto* v = s.parameter(k);
            if (v == nullptr) continue;
            if (first == nullptr) first = v;
            else if (*v != *first) {
                out.push_back(k);
                break;
            }
        }
    }
    return out;
}

std::vector<ScoreGroup> group_scores(std::span<const Score> scores, std::span<const std::string> by) {
    const auto keys = all_keys(scores);
    std::vector<std::string> named;
    for (const auto& b : by) named.push_back(resolve_key(b, keys));
    std::vector<ScoreGroup> groups;
    std::map<std::vector<std::pair<std::string, std::string>>, std::size_t> found;
    for (std::size_t r = 0; r < scores.size(); ++r) {
        const auto& s = scores[r];
        if (!s.traffic) {
            throw Error(fmt::format("cannot group {} over traffic seeds: its trace records no traffic run", s.dataset));
        }
        std::vector<std::pair<std::string, std::string>> setting;
        for (const auto& [k, v] : s.parameters)
            if (!replicate_key(k)) setting.emplace_back(k, v);
        auto [it, added] = found.emplace(setting, groups.size());
        if (added) groups.push_back({setting, {}, {}, {}});
        auto& g = groups[it->second];
        const auto seed = s.traffic->parameters.seed;
        if (std::find(g.traffic_seeds.begin(), g.traffic_seeds.end(), seed) != g.traffic_seeds.end()) {
            throw UsageError(fmt::format("cannot group {} with {}: both have traffic seed {} and every other parameter "
                                         "equal; score them apart",
                                         scores[g.rows.front()].dataset, s.dataset, seed));
        }
        g.traffic_seeds.push_back(seed);
        g.rows.push_back(r);
    }
    // A group is named by the keys given and every other that varies.
    std::vector<std::string> shown = named;
    for (const auto& k : varying_parameters(scores))
        if (!replicate_key(k) && std::find(shown.begin(), shown.end(), k) == shown.end()) shown.push_back(k);
    for (auto& g : groups) {
        if (g.rows.size() < 2) {
            std::string setting;
            for (const auto& k : shown) setting += fmt::format(" {}={}", k, value_of(scores[g.rows.front()], k));
            throw UsageError(fmt::format("cannot give a 95 % interval for{} from {}: it has 1 traffic seed ({}); an "
                                         "interval needs 2 or more",
                                         setting.empty() ? " the group" : setting, scores[g.rows.front()].dataset,
                                         g.traffic_seeds.front()));
        }
        for (const auto& m : metrics()) {
            std::vector<double> values;
            for (const auto r : g.rows) values.push_back(scores[r].*m.member);
            g.metrics.push_back(mean_interval(values));
        }
    }
    return groups;
}

void sort_groups(std::vector<ScoreGroup>& groups, const Metric& metric) {
    const auto m = static_cast<std::size_t>(&metric - metrics().data());
    std::stable_sort(groups.begin(), groups.end(), [&](const ScoreGroup& a, const ScoreGroup& b) {
        return ranks_before(metric, a.metrics[m].mean, b.metrics[m].mean);
    });
}

std::string score_heading(std::span<const Score> scores, const Metric& sort) {
    const auto w = scores.empty() ? RewardWeights{} : scores.front().weights;
    return fmt::format("reward: per step, sum over UAVs of {} * served/vehicles - {} * E_i/E_ref (D30), mean over "
                       "steps; sorted by {}, {} first\n",
                       w.coverage, w.energy, sort.key, sort.higher_is_better ? "highest" : "lowest");
}

std::string score_table(std::span<const Score> scores) {
    const auto extra = extra_columns(scores);
    const auto heads = headings(extra);
    std::vector<std::size_t> width(extra.size());
    std::size_t name_width = 7, source_width = 12;
    for (std::size_t c = 0; c < extra.size(); ++c) width[c] = heads[c].size();
    for (const auto& s : scores) {
        name_width = std::max(name_width, s.dataset.size());
        source_width = std::max(source_width, trajectories_of(s).size());
        for (std::size_t c = 0; c < extra.size(); ++c) width[c] = std::max(width[c], value_of(s, extra[c]).size());
    }
    const auto line = [&](const std::string& name, const std::string& demand, const std::string& seed,
                          const std::string& source, auto&& param, auto&& metric, const std::string& collisions,
                          const std::string& trace) {
        std::string l = fmt::format("{:<{}} {:>12} {:>5} {:<{}}", name, name_width, demand, seed, source, source_width);
        for (std::size_t c = 0; c < extra.size(); ++c) l += fmt::format(" {:<{}}", param(c), width[c]);
        for (const auto& m : metrics()) l += fmt::format(" {:>10}", metric(m));
        return l + fmt::format(" {:>6} {}\n", collisions, trace);
    };
    std::string out = line("dataset", "demand", std::string(traffic::parameter::seed.heading), "trajectories",
                           [&](std::size_t c) { return heads[c]; }, [](const Metric& m) { return std::string(m.heading); },
                           "coll.", "trace");
    for (const auto& s : scores) {
        out += line(
            s.dataset, demand_of(s), seed_of(s), trajectories_of(s), [&](std::size_t c) { return value_of(s, extra[c]); },
            [&](const Metric& m) {
                const double v = s.*m.member;
                return std::isfinite(v) ? fmt::format("{:.{}f}", v * m.table_scale, m.decimals) : std::string("-");
            },
            std::to_string(s.collisions), trace_of(s));
    }
    for (const auto& s : scores) {
        if (!s.idle_uavs.empty()) out += fmt::format("note: {}: {}\n", s.dataset, idle_uavs_note(s.idle_uavs));
    }
    return out;
}

std::string score_csv(std::span<const Score> scores) {
    const auto keys = all_keys(scores);
    std::vector<std::string> head{"dataset", "trace", "split", "trajectory_source", "trace_content_hash"};
    head.insert(head.end(), keys.begin(), keys.end());
    for (const auto& m : metrics()) head.emplace_back(m.key);
    head.insert(head.end(), {"collisions", "steps", "uavs", "duration_s", "idle_uavs"});
    std::string out = csv_line(head);
    for (const auto& s : scores) {
        std::vector<std::string> row{s.dataset, s.trace, s.split.value_or(""), s.trajectory_source, s.trace_content_hash};
        for (const auto& k : keys) {
            const auto* v = s.parameter(k);
            row.push_back(v ? parameter_display(*v) : "");
        }
        for (const auto& m : metrics()) row.push_back(number_csv(s.*m.member));
        std::string idle;
        for (std::size_t i = 0; i < s.idle_uavs.size(); ++i) idle += fmt::format("{}{}", i ? " " : "", s.idle_uavs[i]);
        row.insert(row.end(), {std::to_string(s.collisions), std::to_string(s.steps), std::to_string(s.uavs),
                               fmt::format("{}", s.duration_s), idle});
        out += csv_line(row);
    }
    return out;
}

std::string score_json(std::span<const Score> scores, const Metric& sort) {
    auto rows = json::array();
    for (const auto& s : scores) rows.push_back(score_row(s));
    const json doc = {{"sort", sort.key}, {"reward_weights", weights_json(scores)}, {"scores", rows}};
    return doc.dump(2) + "\n";
}

std::string group_table(std::span<const Score> scores, std::span<const ScoreGroup> groups,
                        std::span<const std::string> by) {
    // The named keys first, then the others that vary, but the seed.
    const auto keys = all_keys(scores);
    std::vector<std::string> columns;
    for (const auto& b : by) columns.push_back(resolve_key(b, keys));
    for (const auto& k : varying_parameters(scores)) {
        if (!replicate_key(k) && std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
    }
    const auto heads = headings(columns);
    std::vector<std::size_t> width;
    for (const auto& h : heads) width.push_back(h.size());
    const auto first = [&](const ScoreGroup& g) -> const Score& { return scores[g.rows.front()]; };
    for (const auto& g : groups)
        for (std::size_t c = 0; c < columns.size(); ++c) width[c] = std::max(width[c], value_of(first(g), columns[c]).size());
    std::string out;
    const auto line = [&](const std::vector<std::string>& params, const std::string& n,
                          const std::vector<std::string>& values) {
        std::string l;
        for (std::size_t c = 0; c < params.size(); ++c) l += fmt::format("{:<{}} ", params[c], width[c]);
        l += fmt::format("{:>3}", n);
        for (const auto& v : values) l += fmt::format(" {:>18}", v);
        return l + "\n";
    };
    std::vector<std::string> metric_heads;
    for (const auto& m : metrics()) metric_heads.emplace_back(m.heading);
    out += line(heads, "n", metric_heads);
    for (const auto& g : groups) {
        std::vector<std::string> params, values;
        for (const auto& c : columns) params.push_back(value_of(first(g), c));
        for (std::size_t m = 0; m < metrics().size(); ++m) values.push_back(interval_text(g.metrics[m], metrics()[m]));
        out += line(params, std::to_string(g.rows.size()), values);
    }
    out += "mean ±half-width of the 95 % interval over traffic seeds (Student's t, n - 1 degrees of freedom)\n";
    return out;
}

std::string group_csv(std::span<const Score> scores, std::span<const ScoreGroup> groups,
                      std::span<const std::string> by) {
    const auto keys = all_keys(scores);
    std::vector<std::string> columns;
    for (const auto& b : by) columns.push_back(resolve_key(b, keys));
    for (const auto& k : keys)
        if (!replicate_key(k) && std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
    std::vector<std::string> head = columns;
    head.insert(head.end(), {"n", "traffic_seeds"});
    for (const auto& m : metrics())
        for (const char* part : {"_mean", "_low", "_high"}) head.push_back(std::string(m.key) + part);
    std::string out = csv_line(head);
    for (const auto& g : groups) {
        std::vector<std::string> row;
        for (const auto& c : columns) row.push_back(value_of(scores[g.rows.front()], c));
        std::string seeds;
        for (std::size_t i = 0; i < g.traffic_seeds.size(); ++i) seeds += fmt::format("{}{}", i ? " " : "", g.traffic_seeds[i]);
        row.insert(row.end(), {std::to_string(g.rows.size()), seeds});
        for (const auto& m : g.metrics) {
            row.insert(row.end(), {number_csv(m.mean), number_csv(m.low()), number_csv(m.high())});
        }
        out += csv_line(row);
    }
    return out;
}

std::string group_json(std::span<const Score> scores, std::span<const ScoreGroup> groups, const Metric& sort) {
    auto rows = json::array();
    for (const auto& g : groups) {
        json row = {{"parameters", parameters_json(g.parameters)}, {"n", g.rows.size()}, {"traffic_seeds", g.traffic_seeds}};
        json datasets = json::array();
        for (const auto r : g.rows) datasets.push_back(scores[r].dataset);
        row["datasets"] = datasets;
        add_metric_intervals(row, g.metrics);
        rows.push_back(std::move(row));
    }
    const json doc = {{"sort", sort.key},
                      {"reward_weights", weights_json(scores)},
                      {"interval", {{"level", 0.95}, {"method", "Student's t over traffic seeds, n - 1 degrees of freedom"}}},
                      {"groups", rows}};
    return doc.dump(2) + "\n";
}

} // namespace davn::pipeline
