// SPDX-License-Identifier: MIT
#include "pipeline/sweep.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/process.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "formats/dataset.hpp"
#include "formats/hash.hpp"
#include "formats/trace.hpp"
#include "models/version.hpp"
#include "pipeline/config.hpp"
#include "pipeline/scenario.hpp"
#include "pipeline/toml_keys.hpp"
#include "traffic/parameters.hpp"
#include "traffic/scenario.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>

namespace davn::pipeline {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string place(const fs::path& file, const toml::source_region& r) { return toml_place(file, r); }

// A value of `key` or each of its list, as given; nothing when absent.
// davn::Error for an empty list.
std::vector<const toml::node*> value_nodes(const toml::table& t, const std::string& key, const std::string& prefix,
                                           const fs::path& file) {
    const auto* n = t.get(key);
    if (n == nullptr) return {};
    std::vector<const toml::node*> out;
    if (const auto* arr = n->as_array()) {
        for (const auto& e : *arr) out.push_back(&e);
        if (out.empty()) throw Error(fmt::format("empty list for '{}{}' at {}", prefix, key, place(file, n->source())));
    } else {
        out.push_back(n);
    }
    return out;
}

std::optional<double> number_of(const toml::node& n) {
    if (auto f = n.as_floating_point()) return f->get();
    if (auto i = n.as_integer()) return static_cast<double>(i->get());
    return std::nullopt;
}

// One value as a parameter of type T holds it: a number; a whole number >= 0
// (seeds); seconds, exactly in milliseconds (durations).
template <class T> T value_as(const toml::node& n, const std::string& key, const fs::path& file) {
    const auto at = place(file, n.source());
    const auto v = number_of(n);
    if (!v) {
        throw Error(fmt::format("wrong type for '{}' at {}: expected a number or a list of numbers", key, at));
    }
    if constexpr (std::is_same_v<T, double>) {
        return *v;
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        if (*v < 0 || *v != std::floor(*v) || *v >= 18446744073709551616.0) {
            throw Error(fmt::format("invalid value {} for '{}' at {}: must be a whole number >= 0", *v, key, at));
        }
        return static_cast<std::uint64_t>(*v);
    } else {
        static_assert(std::is_same_v<T, std::int64_t>, "durations are whole milliseconds");
        if (!std::isfinite(*v) || *v < 0) {
            throw Error(fmt::format("invalid value {} for '{}' at {}: must be seconds >= 0", *v, key, at));
        }
        const double ms = *v * 1000.0;
        const auto whole = static_cast<std::int64_t>(std::llround(ms));
        if (std::abs(ms - static_cast<double>(whole)) > 1e-6 * std::max(1.0, ms)) {
            throw Error(fmt::format("invalid value {} for '{}' at {}: finer than a millisecond", *v, key, at));
        }
        return whole;
    }
}

std::vector<std::uint64_t> whole_numbers(const toml::table& t, const std::string& key, const std::string& prefix,
                                         const fs::path& file) {
    std::vector<std::uint64_t> out;
    for (const auto* n : value_nodes(t, key, prefix, file)) out.push_back(value_as<std::uint64_t>(*n, prefix + key, file));
    return out;
}

void check_keys(const toml::table& t, const std::vector<std::string>& allowed, const std::string& prefix,
                const fs::path& file) {
    check_toml_keys(t, allowed, prefix, file, "sweep");
}

// TOML text of one value node, in the form config keys read.
std::string value_toml(const toml::node& n) {
    if (const auto* str = n.as_string()) {
        return fmt::format("\"{}\"", str->get());
    }
    if (const auto* arr = n.as_array()) {
        std::string out = "[";
        for (std::size_t i = 0; i < arr->size(); ++i) {
            out += (i ? ", " : "") + value_toml(*arr->get(i));
        }
        return out + "]";
    }
    if (auto f = n.as_floating_point()) return fmt::format("{}", f->get());
    if (auto i = n.as_integer()) return fmt::format("{}", i->get());
    if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
    return "{}";  // a table or date: no config key takes one, so applying it reports the key
}


// A traffic parameter outside what a run accepts, as the sweep file's key
// and place: "invalid value 3600.1 s for 'traffic.duration' at s.toml:5:12: ...".
Error traffic_problem(const SweepSpec& spec, const traffic::Problem& p) {
    const auto at = [&](const traffic::ParameterInfo& info) {
        const auto it = spec.traffic_places.find(std::string(info.sweep_key));
        return it != spec.traffic_places.end() ? it->second
                                               : fmt::format("{} (the default)", spec.source.string());
    };
    if (p.other == nullptr) {
        return Error(fmt::format("invalid value {} for 'traffic.{}' at {}: {}", p.value, p.parameter->sweep_key,
                                 at(*p.parameter), p.rule));
    }
    return Error(fmt::format("invalid value {} for 'traffic.{}' at {} with 'traffic.{}' = {} at {}: {}", p.value,
                             p.parameter->sweep_key, at(*p.parameter), p.other->sweep_key, p.other_value,
                             at(*p.other), p.rule));
}

// [traffic]: every combination of the parameters' values, the table's first
// parameter varying slowest; a missing key is the parameter's default. Only
// the parameters of the scenario's demand kind are taken.
std::vector<traffic::Parameters> traffic_runs(const toml::table& tr, const fs::path& file,
                                              const traffic::Scenario& scenario) {
    std::vector<std::string> keys{"scenario"};
    for (const auto& info : traffic::parameter_infos()) keys.emplace_back(info.sweep_key);
    check_keys(tr, keys, "traffic.", file);
    traffic::Parameters first;
    first.demand = scenario.demand;
    std::vector<traffic::Parameters> runs{first};
    const auto& takes = traffic::demand_parameter(scenario.demand);
    traffic::for_each_parameter(
        [&]<class T>(const traffic::Parameter<T>& info, const T&) {
            const std::string key(info.sweep_key);
            const bool applies = traffic::applies(info, scenario.demand);
            if (!applies) {
                if (const auto* n = tr.get(key)) {
                    throw Error(fmt::format("'traffic.{}' at {} does not apply to scenario '{}', whose demand is by "
                                            "{}: give 'traffic.{}'",
                                            key, place(file, n->source()), scenario.name,
                                            traffic::to_string(scenario.demand), takes.sweep_key));
                }
                return;
            }
            const auto nodes = value_nodes(tr, key, "traffic.", file);
            if (nodes.empty()) {
                if (info.required)
                    throw Error(fmt::format("missing 'traffic.{}' in {}: scenario '{}' takes its demand by {}", key,
                                            file.string(), scenario.name, traffic::to_string(scenario.demand)));
                return;
            }
            std::vector<traffic::Parameters> next;
            for (const auto& run : runs) {
                for (const auto* n : nodes) {
                    const T value = value_as<T>(*n, "traffic." + key, file);
                    auto q = run;
                    traffic::for_each_parameter(
                        [&](const traffic::ParameterInfo& i, auto& member) {
                            if constexpr (std::is_same_v<std::decay_t<decltype(member)>, T>) {
                                if (&i == &info) member = value;
                            }
                        },
                        q);
                    next.push_back(q);
                }
            }
            runs = std::move(next);
        },
        traffic::Parameters{});
    return runs;
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
    std::string out;
    for (auto v : seeds) out += (out.empty() ? "" : ", ") + std::to_string(v);
    return "[" + out + "]";
}

// [split] train/val/test: lists of traffic seeds, each one of traffic.seeds,
// no seed in two lists. Seeds in no list belong to no split.
Split load_split(const toml::table& doc, const std::vector<std::uint64_t>& seeds, const fs::path& file) {
    const auto* node = doc.get("split");
    if (node == nullptr) return {};
    const auto* table = node->as_table();
    if (table == nullptr) {
        throw Error(fmt::format("wrong type for 'split' at {}: expected a table, e.g. [split] train = [1, 2]",
                                     place(file, node->source())));
    }
    check_keys(*table, {"train", "val", "test"}, "split.", file);
    Split split;
    std::map<std::uint64_t, std::pair<std::string, std::string>> taken;  // seed -> (key, place)
    for (const char* name : {"train", "val", "test"}) {
        const auto* list = table->get(name);
        if (list == nullptr) continue;
        const auto at = place(file, list->source());
        const auto* arr = list->as_array();
        if (arr == nullptr) {
            throw Error(fmt::format("wrong type for 'split.{}' at {}: expected a list of traffic seeds", name, at));
        }
        std::vector<std::uint64_t> mine;
        for (const auto& e : *arr) {
            const auto i = e.as_integer();
            const auto where = place(file, e.source());
            if (i == nullptr || i->get() < 0) {
                throw Error(fmt::format("wrong type for 'split.{}' at {}: expected whole traffic seeds >= 0",
                                             name, where));
            }
            const auto seed = static_cast<std::uint64_t>(i->get());
            if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) {
                throw Error(fmt::format("invalid seed {} in 'split.{}' at {}: not one of 'traffic.seeds' {}", seed,
                                             name, where, seeds_text(seeds)));
            }
            if (const auto it = taken.find(seed); it != taken.end()) {
                throw Error(fmt::format("seed {} in 'split.{}' at {} is also in 'split.{}' at {}: a traffic seed "
                                             "belongs to one split",
                                             seed, name, where, it->second.first, it->second.second));
            }
            taken.emplace(seed, std::pair{std::string(name), where});
            mine.push_back(seed);
        }
        split.emplace_back(name, std::move(mine));
    }
    return split;
}

} // namespace

SweepSpec load_sweep(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        throw Error(fmt::format("cannot read sweep '{}': no such file", path.string()));
    }
    toml::table doc;
    try {
        doc = toml::parse_file(path.string());
    } catch (const toml::parse_error& e) {
        throw Error(fmt::format("cannot parse {}: {}", place(path, e.source()), e.description()));
    }
    check_keys(doc, {"name", "output", "store", "traffic", "replay", "split"}, "", path);
    SweepSpec s;
    s.source = path;
    s.name = doc["name"].value_or(path.stem().string());
    // The name goes into folder names, Slurm job names and scripts.
    if (s.name.empty() || s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") !=
                              std::string::npos || s.name.front() == '.') {
        const auto* n = doc.get("name");
        throw Error(fmt::format("invalid sweep name '{}' at {}: use letters, digits, '.', '_' and '-'", s.name,
                                     n ? place(path, n->source()) : path.string()));
    }
    // Paths in the file are the file's: they resolve against its folder.
    s.output_dir = doc["output"] ? path.parent_path() / doc["output"].value_or(std::string())
                                 : fs::path("out") / s.name;
    if (auto store = doc["store"].value<std::string>()) {
        s.store_dir = path.parent_path() / *store;
    }

    const toml::table empty;
    const auto* traffic = doc["traffic"].as_table();
    const auto& tr = traffic != nullptr ? *traffic : empty;
    if (const auto* n = tr.get("scenario")) {
        const auto dir = n->value<std::string>();
        if (!dir) {
            throw Error(fmt::format("wrong type for 'traffic.scenario' at {}: expected the scenario folder as a string",
                                    place(path, n->source())));
        }
        s.scenario = path.parent_path() / *dir;
    }
    const auto scenario =
        traffic::load_scenario(s.scenario.empty() ? traffic::default_scenario_dir() : s.scenario);
    s.runs = traffic_runs(tr, path, scenario);
    s.scenario_replay = scenario.replay;
    s.scenario_file = scenario.dir / traffic::scenario_file_name;
    s.scenario_sha256 = scenario.sha256;
    for (const auto& [k, node] : tr) {
        s.traffic_places[std::string(k.str())] = place(path, node.source());
    }
    std::vector<std::uint64_t> seeds;
    for (const auto& run : s.runs)
        if (std::find(seeds.begin(), seeds.end(), run.seed) == seeds.end()) seeds.push_back(run.seed);
    s.split = load_split(doc, seeds, path);

    const auto* replay = doc["replay"].as_table();
    const auto& rp = replay != nullptr ? *replay : empty;
    check_keys(rp, {"config", "seeds", "per_vehicle", "grid"}, "replay.", path);
    if (auto c = rp["config"].value<std::string>()) {
        s.base_config = path.parent_path() / *c;
    }
    s.dataset_seeds = whole_numbers(rp, "seeds", "replay.", path);
    s.per_vehicle = rp["per_vehicle"].value_or(false);

    // Every value of the grid is checked against a config now, not when its
    // job runs.
    Config base = s.base_config.empty() ? Config{} : load_config(s.base_config);
    if (const auto* grid = rp["grid"].as_table()) {
        for (const auto& [k, node] : *grid) {
            const std::string key(k.str());
            const auto where = place(path, k.source());
            const auto* list = node.as_array();
            if (list == nullptr || list->empty()) {
                throw Error(fmt::format("'replay.grid.\"{}\"' at {} needs a non-empty list of values", key, where));
            }
            SweepSpec::Axis axis{key, {}, fmt::format("{} (replay.grid)", where)};
            const bool list_valued = value_text(base, key).starts_with('[');
            for (const auto& v : *list) {
                if (list_valued && !v.is_array()) {
                    throw Error(fmt::format(
                        "'replay.grid.\"{}\"' at {}: the key holds a list, so give a list of lists", key, where));
                }
                const auto text = value_toml(v);
                Config probe = base;
                apply_value_text(probe, key, text, axis.where);  // the key and the value's type
                axis.values.push_back(text);
            }
            s.grid.push_back(std::move(axis));
        }
    }
    return s;
}

namespace {

// The store as seen from the output folder, where every command runs.
fs::path store_from_output(const SweepSpec& spec) {
    if (spec.store_dir.empty()) return ".";
    // Through symlinks, as the commands that run in the output folder see it.
    const auto out = fs::weakly_canonical(fs::absolute(spec.output_dir));
    const auto store = fs::weakly_canonical(fs::absolute(spec.store_dir));
    const auto rel = store.lexically_relative(out);
    return rel.empty() ? store : rel;
}

fs::path in_store(const fs::path& store, const fs::path& p) { return store == "." ? p : store / p; }

// The scenario's files as `to`, which they replace whole: the traffic jobs
// hash what they find there.
void copy_scenario(const fs::path& from, const fs::path& to) {
    const auto scenario = traffic::load_scenario(from);
    fs::create_directories(to.parent_path());
    AtomicOutput out(to, true, AtomicOutput::Kind::directory);
    for (const auto& f : scenario.files) {
        const auto target = out.temp_path() / f;
        fs::create_directories(target.parent_path());
        fs::copy_file(from / f, target);
    }
    out.commit();
}

// A replay of every chain: its config's text and file, and the index's
// grid values.
struct Replay {
    std::string text;
    fs::path config_file;
    std::vector<std::pair<std::string, std::string>> parameters;
    std::string label;
};

// Each replay config once (a plan of many chains replays each with the
// same configs): every combination of the grid, for each dataset seed.
std::vector<Replay> plan_replays(const SweepSpec& spec, SweepPlan& plan) {
    const Config base = spec.base_config.empty() ? Config{} : load_config(spec.base_config);
    const auto& store = plan.store;
    // Every combination of the replay grid, as (key, value) lists.
    std::vector<std::vector<std::pair<std::string, std::string>>> variants{{}};
    for (const auto& axis : spec.grid) {
        std::vector<std::vector<std::pair<std::string, std::string>>> next;
        for (const auto& v : variants) {
            for (const auto& value : axis.values) {
                auto w = v;
                w.emplace_back(axis.key, value);
                next.push_back(std::move(w));
            }
        }
        variants = std::move(next);
    }
    std::vector<std::optional<std::uint64_t>> seeds;
    if (spec.dataset_seeds.empty()) {
        seeds.emplace_back();
    }
    for (auto s : spec.dataset_seeds) {
        seeds.emplace_back(s);
    }

    std::vector<Replay> replays;
    for (const auto& variant : variants) {
        for (const auto& dataset_seed : seeds) {
            Config c = base;
            for (const auto& [k, v] : variant) {
                const auto axis =
                    std::find_if(spec.grid.begin(), spec.grid.end(), [&](const auto& a) { return a.key == k; });
                apply_value_text(c, k, v, axis->where);
            }
            if (dataset_seed) {
                c.seed = *dataset_seed;
            }
            // The combination, once every grid value is in, over the
            // scenario's replay defaults and a road (its area comes with
            // each trace).
            TraceScenario over;
            over.trace = spec.scenario_file.string();
            over.area = Area{};
            over.has_lanes = true;
            over.replay_defaults = spec.scenario_replay;
            validate(scenario_config(c, over));
            Replay r;
            r.text = set_keys_text(c);
            r.config_file = in_store(store, fs::path("configs") / (short_digest(sha256_hex(r.text)) + ".toml"));
            for (const auto& [k, v] : variant) {
                r.parameters.emplace_back(k, v);
                r.label += fmt::format(" {}={}", k, v);
            }
            r.parameters.emplace_back("seed", std::to_string(c.seed));
            plan.configs.emplace_back(r.config_file, r.text);
            replays.push_back(std::move(r));
        }
    }
    return replays;
}

// One run's chain: its traffic job, the ingest of its trace, and a replay
// for each config.
void plan_chain(const SweepSpec& spec, const traffic::Parameters& parameters, const std::vector<Replay>& replays,
                SweepPlan& plan) {
    const auto& store = plan.store;
    traffic::RunInputs inputs;  // what the key takes: the scenario by its hash
    inputs.parameters = parameters;
    inputs.sumo_version = plan.sumo_version;
    inputs.scenario_sha256 = plan.scenario_sha256;
    if (const auto problem = traffic::check(parameters)) {
        throw traffic_problem(spec, *problem);
    }
    const auto traffic_params = traffic::index_parameters(parameters);
    const auto chain = fmt::format("{} {} seed {}", traffic::demand_parameter(parameters.demand).name,
                                   traffic::value_text(traffic::demand_amount(parameters)), parameters.seed);

    SweepJob run;
    run.kind = "traffic";
    run.key = traffic::job_key(inputs);
    run.group = short_digest(run.key);
    run.output = in_store(store, fs::path("runs") / short_digest(run.key));
    // The planned SUMO and scenario travel with the job: a node that has
    // others exits 1 saying which, instead of making a run under this key.
    run.args = {"traffic"};
    for (auto& a : traffic::command_args(parameters)) run.args.push_back(std::move(a));
    if (!plan.scenario.empty()) run.args.insert(run.args.end(), {"--scenario", plan.scenario.string()});
    run.args.insert(run.args.end(), {"--expect-sumo", plan.sumo_version, "--expect-scenario", plan.scenario_sha256, "-o",
                                     run.output.string(), "--if-missing"});
    // The trace is content-addressed: one present under its name is this run's.
    const auto ingest_key = sha256_hex(fmt::format("ingest\n{}\ncontent hash {}\n{}\n", formats::trace_layout,
                                                   formats::content_hash_version, run.key));
    const auto trace = in_store(store, fs::path("traces") / (short_digest(ingest_key) + ".h5"));
    run.args.insert(run.args.end(), {"--trace-if-missing", trace.string()});
    run.label = "traffic " + chain;
    run.parameters = traffic_params;
    const auto run_index = plan.jobs.size();
    plan.jobs.push_back(run);

    SweepJob ingest;
    ingest.kind = "ingest";
    ingest.key = ingest_key;
    ingest.group = run.group;
    ingest.output = trace;
    // The chain's traffic job made the trace already, unless the run was
    // there before its trace: --if-missing keeps what is there.
    ingest.args = {"ingest", run.output.string(), "-o", ingest.output.string(), "--if-missing"};
    ingest.inputs = {run.output};
    ingest.depends = {run_index};
    ingest.label = "ingest " + chain;
    ingest.parameters = traffic_params;
    const auto ingest_index = plan.jobs.size();
    plan.jobs.push_back(ingest);

    for (const auto& replay : replays) {
        SweepJob r;
        r.kind = "replay";
        r.key = sha256_hex(fmt::format("replay\nmodel {}\n{}\ntrace {}\nper_vehicle {}\n{}", models::model_version,
                                       formats::dataset_layout, ingest.key, spec.per_vehicle, replay.text));
        r.group = run.group;
        r.output = in_store(store, fs::path("datasets") / (short_digest(r.key) + ".h5"));
        // --if-missing: another sweep on the store may make the same dataset meanwhile.
        r.args = {"replay", ingest.output.string(), "--config", replay.config_file.string(), "-o",
                  r.output.string(), "--quiet", "--if-missing"};
        if (spec.per_vehicle) {
            r.args.push_back("--per-vehicle");
        }
        r.inputs = {ingest.output, replay.config_file};
        r.depends = {ingest_index};
        r.parameters = traffic_params;
        r.parameters.insert(r.parameters.end(), replay.parameters.begin(), replay.parameters.end());
        r.label = fmt::format("replay {}{}", chain, replay.label);
        plan.jobs.push_back(std::move(r));
    }
}

} // namespace


SweepPlan plan_sweep(const SweepSpec& spec, const std::string& sumo_version, const std::string& scenario_sha256) {
    SweepPlan plan;
    plan.name = spec.name;
    plan.store = store_from_output(spec);
    plan.sumo_version = sumo_version;
    plan.scenario_sha256 = scenario_sha256;
    // Under its own folder's name, which names a scenario without scenario.toml.
    if (!spec.scenario.empty())
        plan.scenario = fs::path("sweep") / "scenarios" / fs::weakly_canonical(fs::absolute(spec.scenario)).filename();
    plan.split = spec.split;  // the index's record; no key depends on it
    plan.sweep_file = fs::path("sweep") / spec.source.filename();
    if (!spec.base_config.empty()) {
        // Beside the sweep file's copy, under another name if they share one.
        const auto name = spec.base_config.filename();
        plan.base_config = fs::path("sweep") / (name == spec.source.filename() ? "base-" + name.string() : name.string());
    }
    const auto replays = plan_replays(spec, plan);
    std::sort(plan.configs.begin(), plan.configs.end());
    plan.configs.erase(std::unique(plan.configs.begin(), plan.configs.end()), plan.configs.end());
    for (const auto& parameters : spec.runs) plan_chain(spec, parameters, replays, plan);
    return plan;
}

void write_plan(const SweepSpec& spec, const SweepPlan& plan, const fs::path& davn_binary) {
    const auto& out = spec.output_dir;
    const auto jobs_file = out / "jobs.json";
    std::error_code ec;
    check_sweep_folder(out, plan.name);
    const auto store = (out / plan.store).lexically_normal();
    std::vector<fs::path> folders{out / "logs", out / "sweep"};
    for (const char* f : store_folders) folders.push_back(store / f);
    for (const auto& d : folders) {
        fs::create_directories(d, ec);
        if (ec) throw Error(fmt::format("cannot make folder '{}': {}", d.string(), ec.message()));
    }
    // A copy of the sweep file and its base config, as a record of what made
    // the folder (a release takes them).
    write_file_atomically(out / plan.sweep_file, read_file(spec.source));
    if (!spec.base_config.empty()) {
        write_file_atomically(out / plan.base_config, read_file(spec.base_config));
    }
    if (!plan.scenario.empty()) copy_scenario(spec.scenario, out / plan.scenario);
    for (const auto& [file, text] : plan.configs) {
        // Named by its content, a config present holds this text unless
        // damaged; a damaged one is rewritten.
        const auto path = out / file;
        if (!fs::exists(path, ec) || sha256_file(path) != sha256_hex(text)) {
            write_file_atomically(path, text);
        }
    }
    AtomicOutput jobs(jobs_file, true);
    {
        std::ofstream to(jobs.temp_path(), std::ios::binary);
        write_plan_json(to, plan, davn_binary);
        to.close();
        if (!to) throw Error(fmt::format("cannot write '{}': {}", jobs.temp_path().string(), std::strerror(errno)));
    }
    jobs.commit();
}
namespace {

std::string log_tail(const fs::path& log, std::size_t lines) {
    std::string out;
    for (const auto& l : last_lines(log, lines)) out += "    " + l + "\n";
    return out;
}

} // namespace

SweepSummary run_sweep(const SweepSpec& spec, const SweepPlan& plan, const fs::path& davn_binary, unsigned parallel,
                       bool show_progress) {
    const auto& out = spec.output_dir;
    write_plan(spec, plan, davn_binary);
    const auto before = plan_status(out, plan);
    for (const auto& m : before.removed) log("sweep: {}", m);

    SweepSummary summary;
    std::vector<GraphJob> graph;
    for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
        const auto& job = plan.jobs[i];
        GraphJob g;
        g.command.program = davn_binary;
        g.command.args = job.args;
        g.command.cwd = out;  // the plan's paths are the output folder's
        g.command.stdout_file = g.command.stderr_file = out / job.log();
        g.depends = job.depends;
        g.done = before.jobs[i] == Found::done;
        summary.reused += g.done ? 1 : 0;
        graph.push_back(std::move(g));
    }
    const auto to_run = plan.jobs.size() - summary.reused;
    log("sweep {}: {} jobs, {} to run, {} up to date, {} at a time", spec.name, plan.jobs.size(), to_run,
        summary.reused, parallel);

    Progress progress(fmt::format("sweep {}", spec.name), static_cast<double>(to_run), "jobs");
    std::size_t finished = 0;
    std::vector<bool> made_by_another(plan.jobs.size(), false);
    const auto state = run_graph(graph, parallel, [&](std::size_t i, const ExitStatus& status) {
        const auto& job = plan.jobs[i];
        std::error_code ec;
        const bool ok = status.ok() && fs::exists(out / job.output, ec);
        if (!ok) {
            log("sweep: {} failed ({}); log {}:\n{}", job.label, status.text(), (out / job.log()).string(),
                log_tail(out / job.log(), 5));
        } else {
            // The job found its output made meanwhile by another writer of the store (keep_existing says so).
            for (const auto& line : last_lines(out / job.log(), 3))
                if (line.ends_with(": another writer made it")) made_by_another[i] = true;
        }
        if (show_progress) progress.update(static_cast<double>(++finished));
        return ok;
    });
    for (std::size_t i = 0; i < state.size(); ++i) {
        if (graph[i].done) continue;
        if (state[i] == JobState::ok) ++(made_by_another[i] ? summary.reused : summary.ran);
        else if (state[i] == JobState::failed) ++summary.failed;
        else if (state[i] == JobState::skipped) ++summary.skipped;
    }
    if (show_progress) {
        progress.finish();
    }
    for (const auto& d : write_index(out, plan, plan_status(out, plan))) {
        summary.datasets.push_back(d.lexically_normal());
    }
    return summary;
}

std::string failures_text(const SweepSummary& s) {
    auto text = fmt::format("{} job{} failed", s.failed, s.failed == 1 ? "" : "s");
    if (s.skipped > 0) text += fmt::format(", {} skipped (they need a failed one)", s.skipped);
    return text;
}

SweepIndex read_sweep_index(const fs::path& output_dir) {
    const auto index = output_dir / "index.json";
    std::error_code ec;
    if (!fs::exists(index, ec)) {
        throw Error(fmt::format("cannot read the sweep folder {}: it has no index.json (made when 'davn sweep' ends)",
                                output_dir.string()));
    }
    SweepIndex out;
    try {
        const auto j = json::parse(read_file(index));
        out.sweep = j.at("sweep").get<std::string>();
        if (j.contains("split")) {
            for (const char* name : {"train", "val", "test"})  // the order sweep files give them
                if (j.at("split").contains(name))
                    out.split.emplace_back(name, j.at("split").at(name).get<std::vector<std::uint64_t>>());
        }
        for (const auto& d : j.at("datasets")) {
            IndexedDataset e;
            e.dataset = d.at("dataset").get<std::string>();
            e.trace = d.at("trace").get<std::string>();
            if (d.contains("split") && !d.at("split").is_null()) e.split = d.at("split").get<std::string>();
            out.datasets.push_back(std::move(e));
        }
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot read {}: {}", index.string(), lower_first(e.what())));
    }
    return out;
}

} // namespace davn::pipeline
