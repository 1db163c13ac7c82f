// SPDX-License-Identifier: MIT
#include "pipeline/benchmark.hpp"

#include "common/data.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "common/version.hpp"
#include "formats/dataset.hpp"
#include "pipeline/config.hpp"
#include "pipeline/isolated.hpp"
#include "models/version.hpp"
#include "pipeline/replay.hpp"
#include "pipeline/sweep.hpp"
#include "pipeline/toml_keys.hpp"
#include "traffic/parameters.hpp"
#include "traffic/scenario.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <unistd.h>

namespace davn::pipeline {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string place(const fs::path& file, const toml::source_region& r) { return toml_place(file, r); }

std::string node_text(const toml::node& n) {
    std::ostringstream out;
    n.visit([&](const auto& v) { out << v; });
    return out.str();
}

void check_keys(const toml::table& t, const std::vector<std::string>& allowed, const std::string& prefix,
                const fs::path& file) {
    check_toml_keys(t, allowed, prefix, file, "task");
}

const toml::table& table_at(const toml::table& doc, const std::string& key, const fs::path& file, bool required) {
    static const toml::table empty;
    const auto* n = doc.get(key);
    if (n == nullptr) {
        if (required) throw Error(fmt::format("missing [{}] in task {}", key, file.string()));
        return empty;
    }
    if (!n->is_table()) throw Error(fmt::format("wrong type for '{}' at {}: expected a table", key, place(file, n->source())));
    return *n->as_table();
}

// A key's value of one type, or its default; davn::Error naming the place for another type.
std::string text_at(const toml::table& t, const std::string& key, const std::string& fallback,
                    const std::string& prefix, const fs::path& file) {
    const auto* n = t.get(key);
    if (n == nullptr) return fallback;
    if (const auto v = n->value<std::string>()) return *v;
    throw Error(fmt::format("wrong type for '{}{}' at {}: expected a string", prefix, key, place(file, n->source())));
}

double number_at(const toml::table& t, const std::string& key, double fallback, const std::string& prefix,
                 const fs::path& file) {
    const auto* n = t.get(key);
    if (n == nullptr) return fallback;
    if (const auto v = n->value<double>(); v && std::isfinite(*v)) return *v;
    throw Error(fmt::format("wrong type for '{}{}' at {}: expected a number", prefix, key, place(file, n->source())));
}

// Every leaf of a table as a dotted key: [replay] "uav.range_m" = 400 or [replay.uav] range_m = 400.
void leaves(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, const toml::node*>>& out) {
    for (const auto& [k, v] : t) {
        const auto key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (const auto* sub = v.as_table()) leaves(*sub, key, out);
        else out.emplace_back(key, &v);
    }
}

// A bundled scenario by name (data/scenarios/NAME), or a folder relative to the task.
fs::path scenario_folder(const std::string& name, const fs::path& file) {
    const auto beside = file.parent_path() / name;
    std::error_code ec;
    if (fs::is_directory(beside, ec)) return fs::absolute(beside).lexically_normal();
    const auto bundled = traffic::default_scenario_dir().parent_path() / name;
    if (fs::is_directory(bundled, ec)) return bundled;
    throw Error(fmt::format("task {}: no scenario '{}': neither a folder beside the task nor one of davn's scenarios "
                            "({})",
                            file.string(), name, bundled.parent_path().string()));
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
    std::string out = "[";
    for (std::size_t i = 0; i < seeds.size(); ++i) out += fmt::format("{}{}", i ? ", " : "", seeds[i]);
    return out + "]";
}

} // namespace

fs::path find_task(const std::string& file_or_name) {
    std::error_code ec;
    if (fs::is_regular_file(file_or_name, ec) || file_or_name.find('/') != std::string::npos ||
        file_or_name.ends_with(".toml"))
        return file_or_name;
    const auto shipped = data_dir() / "benchmarks" / (file_or_name + ".toml");
    if (fs::is_regular_file(shipped, ec)) return shipped;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(data_dir() / "benchmarks", ec))
        if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    throw Error(fmt::format("cannot read task '{}': no such file, nor a task of davn's ({}){}", file_or_name,
                            quoted_choices(names), did_you_mean(file_or_name, names)));
}

BenchmarkTask load_task(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(fmt::format("cannot read task '{}': no such file", path.string()));
    toml::table doc;
    try {
        doc = toml::parse_file(path.string());
    } catch (const toml::parse_error& e) {
        throw Error(fmt::format("cannot parse {}: {}", place(path, e.source()), e.description()));
    }
    check_keys(doc, {"name", "version", "description", "traffic", "split", "replay", "metric", "baselines"}, "", path);
    BenchmarkTask t;
    t.file = path;
    t.name = text_at(doc, "name", "", "", path);
    if (t.name.empty() || slug(t.name) != t.name) {
        throw Error(fmt::format("task {}: 'name' must be a plain name (letters, digits, '.', '-', '_')", path.string()));
    }
    const auto version = doc["version"].value<std::int64_t>();
    if (!version || *version < 1) throw Error(fmt::format("task {}: 'version' must be a whole number >= 1", path.string()));
    t.version = *version;
    t.description = text_at(doc, "description", "", "", path);

    // [traffic]: the sweep's keys but the seeds, which the split gives.
    const auto& tr = table_at(doc, "traffic", path, true);
    for (const auto& [k, v] : tr) {
        const std::string key(k.str());
        if (key == "seeds") {
            throw Error(fmt::format("'traffic.seeds' at {}: a task's traffic seeds are its [split]'s",
                                    place(path, k.source())));
        }
    }
    std::vector<std::string> traffic_keys{"scenario"};
    for (const auto& info : traffic::parameter_infos()) traffic_keys.emplace_back(info.sweep_key);
    traffic_keys.erase(std::remove(traffic_keys.begin(), traffic_keys.end(), "seeds"), traffic_keys.end());
    check_keys(tr, traffic_keys, "traffic.", path);
    for (const auto& [k, v] : tr) {
        if (k.str() != "scenario") t.traffic_toml += fmt::format("{} = {}\n", k.str(), node_text(v));
    }
    const auto scenario = text_at(tr, "scenario", "ring", "traffic.", path);
    const auto folder = scenario_folder(scenario, path);
    const auto loaded = traffic::load_scenario(folder);
    t.scenario = folder == traffic::default_scenario_dir() ? fs::path() : folder;
    t.scenario_name = loaded.name;
    t.scenario_sha256 = loaded.sha256;

    // [split]: train, val, test; the test seeds make the board, so at least two.
    const auto& sp = table_at(doc, "split", path, true);
    check_keys(sp, {"train", "val", "test"}, "split.", path);
    std::set<std::uint64_t> seen;
    for (const char* name : {"train", "val", "test"}) {
        const auto* n = sp.get(name);
        if (n == nullptr) continue;
        const auto* arr = n->as_array();
        std::vector<std::uint64_t> seeds;
        for (std::size_t i = 0; arr && i < arr->size(); ++i) {
            const auto v = arr->get(i)->value<std::int64_t>();
            if (!v || *v < 0) arr = nullptr;
            else seeds.push_back(static_cast<std::uint64_t>(*v));
        }
        if (arr == nullptr) {
            throw Error(fmt::format("wrong type for 'split.{}' at {}: expected a list of traffic seeds >= 0", name,
                                    place(path, n->source())));
        }
        for (const auto s : seeds) {
            if (!seen.insert(s).second) {
                throw Error(fmt::format("seed {} in 'split.{}' at {} is in another split too", s, name,
                                        place(path, n->source())));
            }
        }
        t.split.emplace_back(name, seeds);
    }
    const auto test = std::find_if(t.split.begin(), t.split.end(), [](const auto& s) { return s.first == "test"; });
    if (test == t.split.end() || test->second.size() < 2) {
        throw Error(fmt::format("task {}: 'split.test' must list 2 traffic seeds or more: the board's intervals are "
                                "over them",
                                path.string()));
    }

    // [replay]: one config for every entrant, checked key by key.
    Config config;
    std::vector<std::pair<std::string, const toml::node*>> keys;
    leaves(table_at(doc, "replay", path, false), "", keys);
    for (const auto& [key, node] : keys) {
        if (key == "trajectory.policy" || key.starts_with("trajectory.file")) {
            throw Error(fmt::format("'replay.{}' at {}: the entrants choose their trajectories; a task fixes the rest",
                                    key, place(path, node->source())));
        }
        if (key == "seed") {
            if (const auto v = node->value<std::int64_t>(); v && *v >= 0) config.seed = static_cast<std::uint64_t>(*v);
            else throw Error(fmt::format("invalid 'replay.seed' at {}: a whole number >= 0", place(path, node->source())));
            config.set_at.push_back({"seed", place(path, node->source())});
            continue;
        }
        apply_value_text(config, key, node_text(*node), place(path, node->source()));
    }
    t.replay_toml = set_keys_text(config);

    // [metric] and the baselines.
    const auto& metric = table_at(doc, "metric", path, false);
    check_keys(metric, {"sort", "coverage_weight", "energy_weight"}, "metric.", path);
    t.sort = text_at(metric, "sort", "reward", "metric.", path);
    try {
        find_metric(t.sort, "'metric.sort'");
    } catch (const UsageError& e) {
        throw Error(fmt::format("{} at {}", e.what(), place(path, metric.get("sort")->source())));
    }
    t.weights.coverage = number_at(metric, "coverage_weight", 1.0, "metric.", path);
    t.weights.energy = number_at(metric, "energy_weight", 0.1, "metric.", path);
    if (const auto* b = doc.get("baselines")) {
        const auto* arr = b->as_array();
        for (std::size_t i = 0; arr && i < arr->size(); ++i) {
            const auto v = arr->get(i)->value<std::string>();
            if (!v) arr = nullptr;
            else t.baselines.push_back(*v);
        }
        if (arr == nullptr || t.baselines.empty()) {
            throw Error(fmt::format("wrong type for 'baselines' at {}: expected a list of trajectory.policy names",
                                    place(path, b->source())));
        }
        const std::vector<std::string> policies{"report", "hover", "random-waypoint", "greedy"};
        for (const auto& name : t.baselines) {
            if (std::find(policies.begin(), policies.end(), name) == policies.end()) {
                throw Error(fmt::format("invalid baseline '{}' at {}: a baseline is one of {}{}", name,
                                        place(path, b->source()), quoted_choices(policies), did_you_mean(name, policies)));
            }
        }
    } else {
        // The report's ellipses exist where the scenario defines them (D31).
        const bool ellipses = t.scenario.empty() || static_cast<bool>(toml::parse(loaded.replay).at_path("trajectory.center_x_m"));
        if (ellipses) t.baselines.push_back("report");
        t.baselines.insert(t.baselines.end(), {"hover", "random-waypoint", "greedy"});
    }
    if (std::find(t.baselines.begin(), t.baselines.end(), "hover") == t.baselines.end()) {
        throw Error(fmt::format("task {}: 'baselines' must include \"hover\": the UAVs start at its points", path.string()));
    }

    json content = {{"name", t.name},       {"version", t.version},   {"description", t.description},
                    {"traffic", t.traffic_toml}, {"split", json::object()}, {"replay", t.replay_toml},
                    {"baselines", t.baselines},  {"sort", t.sort},
                    {"weights", reward_weights_json(t.weights)}};
    for (const auto& [name, seeds] : t.split) content["split"][name] = seeds;
    t.sha256 = sha256_hex(fmt::format("davn benchmark task v1\n{}\nscenario {}\n", content.dump(), t.scenario_sha256));
    return t;
}

std::string task_sweep_text(const BenchmarkTask& t) {
    std::vector<std::uint64_t> seeds;
    for (const auto& [name, s] : t.split) seeds.insert(seeds.end(), s.begin(), s.end());
    std::sort(seeds.begin(), seeds.end());
    std::string out = fmt::format("# The sweep of benchmark task '{}' version {} ({}), written by davn benchmark make.\n"
                                  "name = \"benchmark-{}\"\noutput = \".\"\n\n[traffic]\n",
                                  t.name, t.version, t.file.filename().string(), t.name);
    if (!t.scenario.empty()) out += fmt::format("scenario = {}\n", json(t.scenario.string()).dump());
    out += t.traffic_toml;
    out += fmt::format("seeds = {}\n\n[replay]\nconfig = \"task-config.toml\"\n\n[replay.grid]\n\"trajectory.policy\" = [",
                       seeds_text(seeds));
    for (std::size_t i = 0; i < t.baselines.size(); ++i) out += fmt::format("{}\"{}\"", i ? ", " : "", t.baselines[i]);
    out += "]\n\n[split]\n";
    for (const auto& [name, s] : t.split) out += fmt::format("{} = {}\n", name, seeds_text(s));
    return out;
}

std::vector<const TaskTrace*> TaskRecord::test_traces() const {
    std::vector<const TaskTrace*> out;
    for (const auto& t : traces)
        if (t.split == "test") out.push_back(&t);
    return out;
}

nlohmann::json task_record(const BenchmarkTask& task, const SweepSpec& spec, const SweepPlan& plan) {
    json traces = json::array();
    std::map<std::string, json> baselines;
    std::set<std::string> names;
    // The traffic jobs are planned in the order of the sweep's runs.
    std::size_t run_index = 0;
    for (const auto& run : plan.jobs) {
        if (run.kind != "traffic") continue;
        const auto& p = spec.runs.at(run_index++);
        const auto name = traffic::run_label(p, {}, task.scenario_name);
        if (!names.insert(name).second) throw Error(fmt::format("task {}: two traces named {}", task.file.string(), name));
        const auto split = split_of(task.split, p.seed);
        fs::path trace;
        for (const auto& ingest : plan.jobs) {
            if (ingest.kind != "ingest" || plan.jobs[ingest.depends.front()].key != run.key) continue;
            trace = ingest.output;
            for (const auto& r : plan.jobs) {
                if (r.kind != "replay" || plan.jobs[r.depends.front()].key != ingest.key) continue;
                const auto policy = parameters_json(r.parameters).at("trajectory.policy").get<std::string>();
                baselines[policy][name] = r.output.string();
            }
        }
        traces.push_back({{"name", name}, {"split", split ? json(*split) : json(nullptr)}, {"path", trace.string()},
                          {"parameters", parameters_json(run.parameters)}});
    }
    json base = json::array();
    for (const auto& policy : task.baselines) base.push_back({{"policy", policy}, {"datasets", baselines[policy]}});
    return {{"format", benchmark_format},
            {"task", task.name},
            {"version", task.version},
            {"sha256", task.sha256},
            {"description", task.description},
            {"scenario", task.scenario_name},
            {"davn_version", std::string(version())},
            {"model_version", models::model_version},
            {"metric", {{"sort", task.sort},
                        {"reward_weights", reward_weights_json(task.weights)}}},
            {"config", "task-config.toml"},
            {"start", "the hover baseline's positions at each trace's first step (D31)"},
            {"traces", traces},
            {"baselines", base}};
}

TaskRecord read_task_record(const fs::path& dir) {
    const auto file = dir / "task.json";
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
        throw Error(fmt::format("cannot read the benchmark folder {}: it has no task.json (made by 'davn benchmark "
                                "make')",
                                dir.string()));
    }
    TaskRecord r;
    r.dir = dir;
    try {
        const auto j = json::parse(read_file(file));
        if (j.at("format").get<std::string>() != benchmark_format) {
            throw Error(fmt::format("cannot read {}: format '{}', this davn reads '{}'", file.string(),
                                    j.at("format").get<std::string>(), benchmark_format));
        }
        r.task = j.at("task").get<std::string>();
        r.version = j.at("version").get<std::int64_t>();
        r.sha256 = j.at("sha256").get<std::string>();
        r.davn_version = j.at("davn_version").get<std::string>();
        r.model_version = j.at("model_version").get<std::int64_t>();
        r.sort = j.at("metric").at("sort").get<std::string>();
        r.weights.coverage = j.at("metric").at("reward_weights").at("coverage").get<double>();
        r.weights.energy = j.at("metric").at("reward_weights").at("energy").get<double>();
        r.config = j.at("config").get<std::string>();
        for (const auto& t : j.at("traces")) {
            TaskTrace tt;
            tt.name = t.at("name").get<std::string>();
            tt.split = t.at("split").is_null() ? "" : t.at("split").get<std::string>();
            tt.path = t.at("path").get<std::string>();
            tt.traffic_seed = t.at("parameters").at(std::string(traffic::parameter::seed.index_key)).get<std::uint64_t>();
            r.traces.push_back(std::move(tt));
        }
        for (const auto& b : j.at("baselines")) {
            std::map<std::string, fs::path> datasets;
            for (const auto& [name, path] : b.at("datasets").items()) datasets[name] = path.get<std::string>();
            r.baselines.emplace_back(b.at("policy").get<std::string>(), std::move(datasets));
        }
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot read {}: {}", file.string(), lower_first(e.what())));
    }
    return r;
}

std::vector<fs::path> submission_files(const TaskRecord& task, const fs::path& submission) {
    std::error_code ec;
    if (!fs::is_directory(submission, ec)) {
        throw Error(fmt::format("cannot read submission '{}': no such folder (one NAME.csv or NAME.h5 per test trace)",
                                submission.string()));
    }
    const auto tests = task.test_traces();
    std::vector<std::string> test_names;
    for (const auto* t : tests) test_names.push_back(t->name);
    std::map<std::string, fs::path> found;
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(submission)) entries.push_back(e.path());
    std::sort(entries.begin(), entries.end());
    for (const auto& p : entries) {
        const auto name = p.stem().string();
        const auto ext = p.extension().string();
        if (ext != ".csv" && ext != ".h5") {
            throw Error(fmt::format("{}: not a trajectory file (NAME.csv or NAME.h5, NAME a test trace of task '{}')",
                                    p.string(), task.task));
        }
        if (std::find(test_names.begin(), test_names.end(), name) == test_names.end()) {
            const auto other = std::find_if(task.traces.begin(), task.traces.end(), [&](const auto& t) { return t.name == name; });
            if (other != task.traces.end()) {
                throw Error(fmt::format("{}: '{}' is a {} trace of task '{}'; a submission holds its test traces only ({})",
                                        p.string(), name, other->split.empty() ? "unsplit" : other->split, task.task,
                                        quoted_choices(test_names)));
            }
            throw Error(fmt::format("{}: task '{}' has no test trace '{}' (its test traces: {}){}", p.string(), task.task,
                                    name, quoted_choices(test_names), did_you_mean(name, test_names)));
        }
        if (const auto [it, added] = found.emplace(name, p); !added) {
            throw Error(fmt::format("{} and {}: two files for test trace '{}'", it->second.string(), p.string(), name));
        }
    }
    std::vector<fs::path> out;
    for (const auto& name : test_names) {
        const auto it = found.find(name);
        if (it == found.end()) {
            throw Error(fmt::format("submission {} has no file for test trace '{}' of task '{}' ({}.csv or {}.h5)",
                                    submission.string(), name, task.task, name, name));
        }
        out.push_back(it->second);
    }
    return out;
}

LeaderRow leader_row(const TaskRecord& task, std::string name, bool baseline, std::span<const Score> scores) {
    const auto tests = task.test_traces();
    if (scores.size() != tests.size()) {
        throw Error(fmt::format("{}: {} scores for the {} test traces of task '{}'", name, scores.size(), tests.size(),
                                task.task));
    }
    LeaderRow row;
    row.name = std::move(name);
    row.baseline = baseline;
    row.traces = scores.size();
    for (const auto* t : tests)
        if (std::find(row.traffic_seeds.begin(), row.traffic_seeds.end(), t->traffic_seed) == row.traffic_seeds.end())
            row.traffic_seeds.push_back(t->traffic_seed);
    for (const auto& m : metrics()) {
        // Each seed's mean over its traces, then the mean and interval over the seeds.
        std::vector<double> per_seed;
        for (const auto seed : row.traffic_seeds) {
            double sum = 0.0;
            std::size_t n = 0;
            for (std::size_t i = 0; i < tests.size(); ++i) {
                if (tests[i]->traffic_seed != seed) continue;
                sum += scores[i].*m.member;
                ++n;
            }
            per_seed.push_back(sum / static_cast<double>(n));
        }
        row.metrics.push_back(mean_interval(per_seed));
    }
    return row;
}

json leader_row_json(const LeaderRow& row) {
    json r = {{"name", row.name}, {"baseline", row.baseline}, {"traces", row.traces}, {"traffic_seeds", row.traffic_seeds}};
    add_metric_intervals(r, row.metrics);
    return r;
}

namespace {

// The dataset of `policy` over test trace `name`; davn::Error naming task.json when it lists none.
fs::path baseline_dataset(const TaskRecord& task, const std::string& policy, const std::string& name) {
    const auto it = std::find_if(task.baselines.begin(), task.baselines.end(), [&](const auto& b) { return b.first == policy; });
    if (it == task.baselines.end() || !it->second.contains(name)) {
        throw Error(fmt::format("cannot read {}: no {} dataset for trace '{}'", (task.dir / "task.json").string(),
                                policy, name));
    }
    return task.dir / it->second.at(name);
}

// The replay's model must be the baselines': a board compares one model.
void check_model_version(const TaskRecord& task) {
    if (task.model_version != models::model_version) {
        throw Error(fmt::format("cannot score on {}: its baselines were made with model version {} (davn {}), this "
                                "davn replays with model version {}; make the benchmark again",
                                task.dir.string(), task.model_version, task.davn_version, models::model_version));
    }
}

// The first problem of a submission's positions (the replay's dataset)
// against the task's rules: the UAVs start where the hover baseline's are
// at the first step, and move no faster than their speeds (D30's limits,
// which davn.Env clips to); none when they keep them.
std::string rule_broken(const fs::path& file, const fs::path& dataset, const fs::path& hover) {
    const formats::DatasetReader mine(dataset), start(hover);
    const auto a = mine.read(), b = start.read();
    Config c;
    apply_config_text(c, mine.info().config, dataset.string());
    const auto& p = c.params;
    const auto U = static_cast<std::size_t>(mine.info().uav_count), F = formats::feature_count;
    if (U != static_cast<std::size_t>(start.info().uav_count)) {
        return fmt::format("{}: {} UAVs; the task flies {}", file.string(), U, start.info().uav_count);
    }
    const auto xyz = [&](const formats::DatasetColumns& d, std::size_t t, std::size_t i) {
        const auto* o = &d.observations[(t * U + i) * F];
        return std::array<double, 3>{o[0], o[1], o[2]};
    };
    constexpr double start_tolerance_m = 1e-3;
    for (std::size_t i = 0; i < U; ++i) {
        const auto m = xyz(a, 0, i), h = xyz(b, 0, i);
        if (std::hypot(m[0] - h[0], m[1] - h[1], m[2] - h[2]) > start_tolerance_m) {
            return fmt::format("{}: UAV {} starts at ({}, {}, {}), not at the task's start position ({}, {}, {}) (the "
                               "hover baseline's first step, within 1 mm)",
                               file.string(), i + 1, m[0], m[1], m[2], h[0], h[1], h[2]);
        }
    }
    const double dt = p.scenario.step_s, vz = p.trajectory.vertical_speed_kmh / 3.6;
    constexpr double rounding = 1.0 + 1e-9;
    for (std::size_t t = 1; t < a.time.size(); ++t) {
        for (std::size_t i = 0; i < U; ++i) {
            const auto from = xyz(a, t - 1, i), to = xyz(a, t, i);
            const double vh = p.uav.speeds_kmh.at(i) / 3.6;
            const double h = std::hypot(to[0] - from[0], to[1] - from[1]), v = std::abs(to[2] - from[2]);
            if (h > vh * dt * rounding + 1e-9 || v > vz * dt * rounding + 1e-9) {
                return fmt::format("{}: UAV {} moves {:.3f} m across and {:.3f} m up or down from step {} to {} (t = "
                                   "{} s): more than its {} km/h and {} km/h allow in a {} s step",
                                   file.string(), i + 1, h, v, t - 1, t, a.time[t], p.uav.speeds_kmh.at(i),
                                   p.trajectory.vertical_speed_kmh, dt);
            }
            if (to[2] < p.trajectory.z_min_m - 1e-9 || to[2] > p.trajectory.z_max_m + 1e-9) {
                return fmt::format("{}: UAV {} is at z = {} m at step {} (t = {} s), outside [{}, {}] m", file.string(),
                                   i + 1, to[2], t, a.time[t], p.trajectory.z_min_m, p.trajectory.z_max_m);
            }
        }
    }
    return {};
}

} // namespace

std::vector<Score> score_baseline(const TaskRecord& task, const std::string& policy) {
    std::vector<Score> out;
    for (const auto* t : task.test_traces()) {
        const auto path = baseline_dataset(task, policy, t->name);
        const auto row = read_isolated_json(path, [&] { return score_row(score_dataset(path, task.weights)); });
        out.push_back(score_from_row(row, path));
    }
    return out;
}

std::vector<Score> score_submission(const TaskRecord& task, const fs::path& submission) {
    check_model_version(task);
    const auto files = submission_files(task, submission);
    const auto tests = task.test_traces();
    const auto config = load_config(task.dir / task.config);
    // The replays' datasets are scratch: only their scores stay.
    // What killed scorings left: their scratch folders, whose locks no one holds.
    for (const auto& t : temporaries_in(fs::temp_directory_path(), std::chrono::hours(6))) {
        std::error_code ec;
        if (!t.alive && t.target.filename().string().starts_with("davn-benchmark-score-")) fs::remove_all(t.path, ec);
    }
    // Named by this process: another scoring at the same time has its own, and no lock to wait for.
    const AtomicOutput scratch(fs::temp_directory_path() / fmt::format("davn-benchmark-score-{}", ::getpid()), true,
                               AtomicOutput::Kind::directory);
    std::vector<Score> out;
    for (std::size_t i = 0; i < files.size(); ++i) {
        ReplayOptions opt;
        opt.trace = task.dir / tests[i]->path;
        opt.output = scratch.temp_path() / (tests[i]->name + ".h5");
        opt.trajectories = files[i];
        opt.config = config;
        opt.progress = false;
        replay(opt);
        const auto hover = baseline_dataset(task, "hover", tests[i]->name);
        const auto row = read_isolated_json(opt.output, [&] {
            return nlohmann::json{{"broken", rule_broken(files[i], opt.output, hover)},
                                  {"score", score_row(score_dataset(opt.output, task.weights))}};
        });
        if (const auto broken = row.at("broken").get<std::string>(); !broken.empty()) throw Error(broken);
        out.push_back(score_from_row(row.at("score"), opt.output));
    }
    return out;
}

void rank_rows(const TaskRecord& task, std::vector<LeaderRow>& rows) {
    const auto found = std::find_if(metrics().begin(), metrics().end(), [&](const Metric& m) { return m.key == task.sort; });
    if (found == metrics().end()) {
        throw Error(fmt::format("cannot read {}: no metric '{}' to sort by", (task.dir / "task.json").string(), task.sort));
    }
    const auto& metric = *found;
    const auto m = static_cast<std::size_t>(&metric - metrics().data());
    std::stable_sort(rows.begin(), rows.end(), [&](const LeaderRow& a, const LeaderRow& b) {
        return ranks_before(metric, a.metrics[m].mean, b.metrics[m].mean);
    });
}

std::string leaderboard_markdown(const TaskRecord& task, const std::vector<LeaderRow>& rows) {
    std::string out = fmt::format("Task `{}` version {}, sha256 `{}`; baselines made by davn {}, scored by davn {} "
                                  "(model version {}).\n",
                                  task.task, task.version, task.sha256, task.davn_version, version(),
                                  models::model_version);
    const auto tests = task.test_traces();
    out += fmt::format("{} test traces over traffic seeds {}; sorted by {}; reward weights coverage {}, energy {} "
                       "(D30). Each cell: mean over the seeds ± half-width of the 95 % interval (Student's t).\n\n",
                       tests.size(), rows.empty() ? "" : seeds_text(rows.front().traffic_seeds), task.sort,
                       task.weights.coverage, task.weights.energy);
    out += "| rank | entry |";
    std::string rule = "|---:|---|";
    for (const auto& m : metrics()) {
        out += fmt::format(" {} |", m.heading);
        rule += "---:|";
    }
    out += "\n" + rule + "\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const auto& row = rows[r];
        // A '|' in a name would end its cell.
        std::string name;
        for (const char c : row.name) name += c == '|' ? std::string("\\|") : std::string(1, c);
        out += fmt::format("| {} | {} |", r + 1, row.baseline ? name + " (baseline)" : "**" + name + "**");
        for (std::size_t m = 0; m < metrics().size(); ++m) {
            const auto& v = row.metrics[m];
            const auto& metric = metrics()[m];
            if (!std::isfinite(v.mean)) out += " - |";
            else out += fmt::format(" {:.{}f} ± {:.{}f} |", v.mean * metric.table_scale, metric.decimals,
                                    v.half_width * metric.table_scale, metric.decimals);
        }
        out += "\n";
    }
    return out;
}

std::string leaderboard_json(const TaskRecord& task, const std::optional<LeaderRow>& submission,
                             const std::vector<LeaderRow>& rows) {
    json board = json::array();
    for (const auto& r : rows) board.push_back(leader_row_json(r));
    const json doc = {{"task", {{"name", task.task}, {"version", task.version}, {"sha256", task.sha256}}},
                      {"davn_version", std::string(version())},
                      {"baselines_davn_version", task.davn_version},
                      {"model_version", models::model_version},
                      {"metric", {{"sort", task.sort},
                                  {"reward_weights", reward_weights_json(task.weights)}}},
                      {"interval", {{"level", 0.95}, {"method", "Student's t over the test traffic seeds, n - 1 degrees of freedom"}}},
                      {"submission", submission ? leader_row_json(*submission) : json(nullptr)},
                      {"leaderboard", board}};
    return doc.dump(2) + "\n";
}

} // namespace davn::pipeline
