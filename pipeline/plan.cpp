// SPDX-License-Identifier: MIT
#include "pipeline/plan.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "traffic/parameters.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <cstring>
#include <cerrno>
#include <map>
#include <unordered_map>

namespace davn::pipeline {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

json node_json(const toml::node& n) {
    if (auto f = n.as_floating_point()) return f->get();
    if (auto i = n.as_integer()) return i->get();
    if (auto b = n.as_boolean()) return b->get();
    if (auto s = n.as_string()) return s->get();
    if (const auto* arr = n.as_array()) {
        json out = json::array();
        for (const auto& e : *arr) out.push_back(node_json(e));
        return out;
    }
    return nullptr;
}

json split_json(const Split& split) {
    json out = json::object();
    for (const auto& [name, seeds] : split) out[name] = seeds;
    return out;
}

// A temporary older than this on another host belongs to a killed job: a
// live SUMO run or ingest touches its files every few seconds.
constexpr std::chrono::hours stale_after{6};

} // namespace

// A parameter (TOML text, as the sweep file gave it) as a typed JSON value.
json parameter_json(const std::string& text) {
    try {
        const auto doc = toml::parse("value = " + text);
        return node_json(*doc.get("value"));
    } catch (const toml::parse_error&) {
        return text;
    }
}

std::string parameter_text(const json& v) {
    if (v.is_string()) return json(v.get<std::string>()).dump();  // TOML basic strings escape as JSON does
    if (v.is_array()) {
        std::string out = "[";
        for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + parameter_text(v[i]);
        return out + "]";
    }
    return v.dump();
}

json parameters_json(const std::vector<std::pair<std::string, std::string>>& parameters) {
    // A plan repeats a few values many times: each is parsed once.
    thread_local std::unordered_map<std::string, json> parsed;
    json out = json::object();
    for (const auto& [k, v] : parameters) {
        auto it = parsed.find(v);
        if (it == parsed.end()) it = parsed.emplace(v, parameter_json(v)).first;
        out[k] = it->second;
    }
    return out;
}


std::optional<std::string> split_of(const Split& split, std::uint64_t traffic_seed) {
    for (const auto& [name, seeds] : split) {
        if (std::find(seeds.begin(), seeds.end(), traffic_seed) != seeds.end()) return name;
    }
    return std::nullopt;
}

fs::path SweepJob::log() const { return fs::path("logs") / fmt::format("{}-{}.log", kind, short_digest(key)); }

fs::path SweepJob::done_marker() const { return kind == "traffic" ? output / "manifest.json" : output; }

std::optional<std::string> sweep_in(const fs::path& output_dir) {
    // Only the header matters: parsing stops at the jobs, which follow it.
    struct Stop {};
    for (const char* name : {"jobs.json", "index.json"}) {
        const auto file = output_dir / name;
        std::error_code ec;
        if (!fs::exists(file, ec)) continue;
        std::optional<std::string> sweep;
        std::string last_key;
        try {
            // Streamed from the file: a big plan's jobs are never read.
            std::ifstream in(file, std::ios::binary);
            if (!in) throw Error(fmt::format("cannot read '{}': {}", file.string(), std::strerror(errno)));
            const auto header = json::parse(in, [&](int depth, json::parse_event_t event, json& parsed) {
                if (depth == 1 && event == json::parse_event_t::key) {
                    last_key = parsed.get<std::string>();
                    if (last_key == "jobs") throw Stop{};
                }
                if (depth == 1 && event == json::parse_event_t::value && last_key == "sweep" && parsed.is_string()) {
                    sweep = parsed.get<std::string>();
                }
                return depth < 2;
            });
            static_cast<void>(header);  // what matters was taken on the way
        } catch (const Stop&) {
        } catch (const json::exception& e) {
            throw Error(fmt::format("cannot read {}: {}", file.string(), lower_first(e.what())));
        }
        if (sweep) return sweep;
    }
    return std::nullopt;
}

void check_sweep_folder(const fs::path& output_dir, const std::string& name) {
    const auto other = sweep_in(output_dir);
    if (other && *other != name) {
        throw UsageError(fmt::format(
            "cannot use {} for sweep '{}': it holds sweep '{}'; give each sweep its own output folder, and let "
            "them share runs and traces with store = \"...\" in the sweep files",
            output_dir.string(), name, *other));
    }
}

void write_plan_json(std::ostream& to, const SweepPlan& plan, const fs::path& davn) {
    using ordered_json = nlohmann::ordered_json;  // a job's fields in reading order
    // The header in a fixed order, then one job per line: a 100 000-job plan
    // stays readable with grep and diff. Each line is made, written and
    // dropped in turn: the plan's text never stands whole in memory.
    std::vector<std::pair<std::string, json>> header{
        {"format", plan_format},
        {"sweep", plan.name},
        {"davn", davn.string()},
        {"store", plan.store.string()},
        {"sumo_version", plan.sumo_version},
        {"scenario_sha256", plan.scenario_sha256},
        {"sweep_file", plan.sweep_file.string()},
        {"base_config", plan.base_config.empty() ? json(nullptr) : json(plan.base_config.string())}};
    // Only a sweep with a [split] or a scenario has one: older plans read the same.
    if (!plan.scenario.empty()) header.emplace_back("scenario", plan.scenario.string());
    if (!plan.split.empty()) header.emplace_back("split", split_json(plan.split));
    to << "{\n";
    for (const auto& [k, v] : header) to << fmt::format("  {}: {},\n", json(k).dump(), v.dump());
    to << "  \"jobs\": [\n";
    for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
        const auto& j = plan.jobs[i];
        ordered_json command = ordered_json::array({"davn"});
        for (const auto& a : j.args) command.push_back(a);
        ordered_json inputs = ordered_json::array();
        for (const auto& p : j.inputs) inputs.push_back(p.string());
        ordered_json depends = ordered_json::array();
        for (auto d : j.depends) depends.push_back(plan.jobs[d].key);
        const ordered_json line{{"kind", j.kind},
                                {"key", j.key},
                                {"group", j.group},
                                {"label", j.label},
                                {"command", std::move(command)},
                                {"inputs", std::move(inputs)},
                                {"outputs", ordered_json::array({j.output.string()})},
                                {"log", j.log().string()},
                                {"depends", std::move(depends)},
                                {"parameters", parameters_json(j.parameters)}};
        to << "    " << line.dump() << (i + 1 < plan.jobs.size() ? ",\n" : "\n");
    }
    to << "  ]\n}\n";
}

SweepPlan read_plan(const fs::path& jobs_json) {
    SweepPlan plan;
    std::map<std::string, std::size_t> index;  // key -> job
    const auto where = [&] { return fmt::format("cannot read {}: job {}", jobs_json.string(), plan.jobs.size()); };
    // Each job becomes a SweepJob as soon as it is parsed and leaves the
    // JSON tree at once: a 100 000-job plan is never a tree in memory.
    const auto take_job = [&](const json& x) {
        SweepJob job;
        job.kind = x.at("kind").get<std::string>();
        job.key = x.at("key").get<std::string>();
        job.group = x.at("group").get<std::string>();
        job.label = x.at("label").get<std::string>();
        const auto command = x.at("command").get<std::vector<std::string>>();
        job.args.assign(command.begin() + (command.empty() ? 0 : 1), command.end());
        for (const auto& p : x.at("inputs")) job.inputs.emplace_back(p.get<std::string>());
        job.output = x.at("outputs").at(0).get<std::string>();
        for (const auto& d : x.at("depends")) {
            const auto it = index.find(d.get<std::string>());
            if (it == index.end()) {
                throw Error(fmt::format("{}: it depends on '{}', which no earlier job is", where(),
                                        d.get<std::string>()));
            }
            job.depends.push_back(it->second);
        }
        for (const auto& [k, v] : x.at("parameters").items()) job.parameters.emplace_back(k, v.dump());
        // The chain's shape: what the index and the status rely on.
        const auto depends_on = [&](const char* kind) {
            return job.depends.size() == 1 && plan.jobs[job.depends[0]].kind == kind;
        };
        const bool shaped = job.kind == "traffic"  ? job.depends.empty()
                            : job.kind == "ingest" ? depends_on("traffic") && job.inputs.size() == 1
                            : job.kind == "replay" ? depends_on("ingest") && job.inputs.size() == 2
                                                   : false;
        if (!shaped) {
            throw Error(fmt::format("{}: a {} job with {} dependencies and {} inputs is none davn plans", where(),
                                    job.kind, job.depends.size(), job.inputs.size()));
        }
        index[job.key] = plan.jobs.size();
        plan.jobs.push_back(std::move(job));
    };
    json j;
    try {
        bool in_jobs = false;
        std::string last_key, format;
        j = json::parse(read_file(jobs_json), [&](int depth, json::parse_event_t event, json& parsed) {
            if (depth == 1 && event == json::parse_event_t::key) {
                last_key = parsed.get<std::string>();
                in_jobs = last_key == "jobs";
                // Another format's jobs are not read as this one's.
                if (in_jobs && format != plan_format) {
                    throw Error(fmt::format("cannot read {}: format is '{}', expected '{}'", jobs_json.string(),
                                            format, plan_format));
                }
            }
            if (depth == 1 && event == json::parse_event_t::value && last_key == "format" && parsed.is_string()) {
                format = parsed.get<std::string>();
            }
            if (in_jobs && depth == 2 && event == json::parse_event_t::object_end) {
                take_job(parsed);
                return false;
            }
            return true;
        });
    } catch (const json::exception& e) {
        throw Error(fmt::format("{}: {}", where(), lower_first(e.what())));
    }
    try {
        if (j.value("format", "") != plan_format) {
            throw Error(fmt::format("cannot read {}: format is '{}', expected '{}'", jobs_json.string(),
                                    j.value("format", ""), plan_format));
        }
        plan.name = j.at("sweep").get<std::string>();
        plan.store = j.at("store").get<std::string>();
        plan.sumo_version = j.at("sumo_version").get<std::string>();
        plan.scenario_sha256 = j.at("scenario_sha256").get<std::string>();
        plan.sweep_file = j.at("sweep_file").get<std::string>();
        if (!j.at("base_config").is_null()) plan.base_config = j.at("base_config").get<std::string>();
        if (j.contains("scenario")) plan.scenario = j.at("scenario").get<std::string>();
        if (j.contains("split")) {
            for (const char* name : {"train", "val", "test"}) {
                if (j.at("split").contains(name)) {
                    plan.split.emplace_back(name, j.at("split").at(name).get<std::vector<std::uint64_t>>());
                }
            }
        }
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot read {}: {}", jobs_json.string(), lower_first(e.what())));
    }
    return plan;
}

PlanStatus plan_status(const fs::path& output_dir, const SweepPlan& plan) {
    PlanStatus s;
    std::map<fs::path, bool> live;  // target -> a live temporary of it
    const auto store = (output_dir / plan.store).lexically_normal();
    std::vector<fs::path> folders{output_dir, output_dir / "sweep", output_dir / "slurm"};
    for (const char* f : store_folders) folders.push_back(store / f);
    for (const auto& folder : folders) {
        remove_stale_locks(folder);  // a killed writer's, after its commit: nothing to say
        for (const auto& t : temporaries_in(folder, stale_after)) {
            if (t.alive) {
                live[t.target.lexically_normal()] = true;
                continue;
            }
            std::error_code ec;
            fs::remove_all(t.path, ec);
            s.removed.push_back(ec ? fmt::format("cannot remove the stale temporary {} ({}): {}", t.path.string(),
                                                 t.why_stale, ec.message())
                                   : fmt::format("removed the stale temporary {} ({})", t.path.string(), t.why_stale));
        }
    }
    for (const auto& job : plan.jobs) {
        std::error_code ec;
        const auto output = output_dir / job.output;
        Found f = Found::missing;
        if (fs::exists(output_dir / job.done_marker(), ec)) {
            f = Found::done;
            ++s.done;
        } else if (live.contains(output.lexically_normal()) || OutputLock::held(output)) {
            f = Found::running;
            ++s.running;
        } else if (fs::exists(output_dir / job.log(), ec)) {
            f = Found::failed;
            ++s.failed;
        } else {
            ++s.missing;
        }
        s.jobs.push_back(f);
    }
    return s;
}

std::vector<fs::path> write_index(const fs::path& output_dir, const SweepPlan& plan, const PlanStatus& status) {
    json datasets = json::array();
    std::vector<fs::path> listed;
    std::size_t replays = 0;
    for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
        const auto& j = plan.jobs[i];
        if (j.kind != "replay") continue;
        ++replays;
        if (status.jobs[i] != Found::done) continue;
        const auto& ingest = plan.jobs[j.depends.front()];
        const auto& run = plan.jobs[ingest.depends.front()];
        json entry{{"dataset", j.output.string()},
                   {"key", j.key},
                   {"config", j.inputs.at(1).string()},
                   {"trace", ingest.output.string()},
                   {"run", run.output.string()},
                   {"parameters", parameters_json(j.parameters)}};
        if (!plan.split.empty()) {
            // Null for a traffic seed the split leaves out.
            const auto seed =
                parameters_json(run.parameters).at(std::string(traffic::parameter::seed.index_key)).get<std::uint64_t>();
            const auto name = split_of(plan.split, seed);
            entry["split"] = name ? json(*name) : json(nullptr);
        }
        datasets.push_back(std::move(entry));
        listed.push_back(output_dir / j.output);
    }
    json index = {{"sweep", plan.name}, {"sweep_file", plan.sweep_file.string()}};
    if (!plan.base_config.empty()) index["base_config"] = plan.base_config.string();
    index["store"] = plan.store.string();
    if (!plan.split.empty()) index["split"] = split_json(plan.split);
    index["complete"] = listed.size() == replays;
    index["datasets"] = datasets;
    write_file_atomically(output_dir / "index.json", index.dump(2) + "\n");
    return listed;
}

} // namespace davn::pipeline
