// SPDX-License-Identifier: MIT
#include "release/release.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "common/version.hpp"
#include "formats/dataset.hpp"
#include "formats/h5.hpp"
#include "formats/hash.hpp"
#include "formats/isolated.hpp"
#include "formats/repack.hpp"
#include "formats/trace.hpp"
#include "pipeline/score.hpp"
#include "pipeline/validate.hpp"
#include "release/archive.hpp"
#include "release/bag.hpp"
#include "release/describe.hpp"
#include "release/metadata.hpp"
#include "traffic/manifest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <chrono>
#include <cstdlib>
#include <map>
#include <set>

namespace davn::release {

namespace fs = std::filesystem;
using json = nlohmann::json;

// --- the record ----------------------------------------------------------------

const TraceRecord& ReleaseRecord::trace(const std::string& wanted) const {
    for (const auto& t : traces) {
        if (t.name == wanted) return t;
    }
    throw Error(fmt::format("the release record names trace '{}', which it does not list", wanted));
}

const RunRecord* ReleaseRecord::run_of(const TraceRecord& t) const {
    if (!t.run) return nullptr;
    for (const auto& r : runs) {
        if (r.name == *t.run) return &r;
    }
    throw Error(fmt::format("the release record names run '{}', which it does not list", *t.run));
}

std::string dataset_path(const DatasetRecord& d) { return "data/datasets/" + d.name + ".h5"; }
std::string config_path(const DatasetRecord& d) { return "data/configs/" + d.name + ".toml"; }
std::string trace_path(const TraceRecord& t) { return "data/traces/" + t.name + ".h5"; }
std::string run_path(const RunRecord& r) { return "data/runs/" + r.name; }

json to_json(const ReleaseRecord& r) {
    json runs = json::array(), traces = json::array(), datasets = json::array();
    for (const auto& x : r.runs) {
        runs.push_back({{"name", x.name},
                        {"path", run_path(x)},
                        {"job", x.job},
                        {"parameters", traffic::parameters_json(x.inputs.parameters)},
                        {"sumo_version", x.inputs.sumo_version},
                        {"scenario_sha256", x.inputs.scenario_sha256},
                        {"scenario", x.inputs.scenario_name},
                        {"fcd", x.fcd}});
    }
    for (const auto& t : r.traces) {
        traces.push_back({{"name", t.name},
                          {"path", trace_path(t)},
                          {"content_hash", t.content_hash},
                          {"run", t.run ? json(*t.run) : json(nullptr)},
                          {"steps", t.steps},
                          {"records", t.records},
                          {"vehicles", t.vehicles}});
    }
    for (const auto& d : r.datasets) {
        datasets.push_back({{"name", d.name},
                            {"path", dataset_path(d)},
                            {"config", config_path(d)},
                            {"key", d.key},
                            {"trace", d.trace},
                            {"content_hash", d.content_hash},
                            {"config_sha256", d.config_sha256},
                            {"davn_version", d.davn_version},
                            {"davn_commit", d.davn_commit},
                            {"model_version", d.model_version},
                            {"seed", d.seed},
                            {"steps", d.steps},
                            {"uavs", d.uavs},
                            {"trajectory_source", d.trajectory_source},
                            {"parameters", d.parameters},
                            {"score", d.score}});
    }
    return {{"format", release_format},
            {"name", r.name},
            {"version", r.version},
            {"date", r.date},
            {"creators", r.creators},
            {"publisher", r.publisher},
            {"license", r.license},
            {"davn", {{"version", r.davn_version}, {"commit", r.davn_commit}}},
            {"sweep", {{"name", r.sweep_name}, {"files", r.sweep_files}}},
            {"runs", runs},
            {"traces", traces},
            {"datasets", datasets}};
}

namespace {

// Names become paths in the bag: plain names only, each once, and every
// reference resolved.
void check_record(const ReleaseRecord& r, const std::string& source) {
    auto bad = [&](const std::string& what) { return Error(fmt::format("cannot read {}: {}", source, what)); };
    auto plain = [&](const std::string& kind, const std::string& name, std::set<std::string>& seen) {
        if (name.empty() || name == "." || name == ".." || slug(name) != name) {
            throw bad(fmt::format("{} name '{}' is not a plain name (letters, digits, '.', '-', '_')", kind, name));
        }
        if (!seen.insert(name).second) throw bad(fmt::format("{} '{}' is listed twice", kind, name));
    };
    std::set<std::string> runs, traces, datasets, sweep;
    for (const auto& x : r.runs) plain("run", x.name, runs);
    for (const auto& x : r.traces) {
        plain("trace", x.name, traces);
        if (x.run && !runs.contains(*x.run)) throw bad(fmt::format("trace '{}' names run '{}', which it does not list", x.name, *x.run));
    }
    for (const auto& x : r.datasets) {
        plain("dataset", x.name, datasets);
        if (!traces.contains(x.trace)) {
            throw bad(fmt::format("dataset '{}' names trace '{}', which it does not list", x.name, x.trace));
        }
    }
    for (const auto& f : r.sweep_files) {
        const std::string folder = "data/sweep/";
        if (!f.starts_with(folder)) throw bad(fmt::format("sweep file '{}' is not under {}", f, folder));
        plain("sweep file", f.substr(folder.size()), sweep);
    }
    if (r.creators.empty()) throw bad("it names no creator");
}

} // namespace

ReleaseRecord release_from_json(const std::string& text, const std::string& source) {
    try {
        const auto j = json::parse(text);
        if (j.value("format", "") != release_format) {
            throw Error(fmt::format("cannot read {}: its format is '{}', not {}", source, j.value("format", ""),
                                    release_format));
        }
        ReleaseRecord r;
        r.name = j.at("name").get<std::string>();
        r.version = j.at("version").get<std::string>();
        r.date = j.at("date").get<std::string>();
        r.creators = j.at("creators").get<std::vector<std::string>>();
        r.publisher = j.at("publisher").get<std::string>();
        r.license = j.at("license").get<std::string>();
        r.davn_version = j.at("davn").at("version").get<std::string>();
        r.davn_commit = j.at("davn").at("commit").get<std::string>();
        r.sweep_name = j.at("sweep").at("name").get<std::string>();
        r.sweep_files = j.at("sweep").at("files").get<std::vector<std::string>>();
        for (const auto& x : j.at("runs")) {
            RunRecord run;
            run.name = x.at("name").get<std::string>();
            run.job = x.at("job").get<std::string>();
            run.inputs.parameters = traffic::parameters_from_json(x.at("parameters"));
            run.inputs.sumo_version = x.at("sumo_version").get<std::string>();
            run.inputs.scenario_sha256 = x.at("scenario_sha256").get<std::string>();
            run.inputs.scenario_name = x.value("scenario", std::string("ring"));  // releases before scenarios
            run.fcd = x.at("fcd").get<bool>();
            r.runs.push_back(std::move(run));
        }
        for (const auto& x : j.at("traces")) {
            TraceRecord t;
            t.name = x.at("name").get<std::string>();
            t.content_hash = x.at("content_hash").get<std::string>();
            if (!x.at("run").is_null()) t.run = x.at("run").get<std::string>();
            t.steps = x.at("steps").get<std::uint64_t>();
            t.records = x.at("records").get<std::uint64_t>();
            t.vehicles = x.at("vehicles").get<std::uint64_t>();
            r.traces.push_back(std::move(t));
        }
        for (const auto& x : j.at("datasets")) {
            DatasetRecord d;
            d.name = x.at("name").get<std::string>();
            d.key = x.at("key").get<std::string>();
            d.trace = x.at("trace").get<std::string>();
            d.content_hash = x.at("content_hash").get<std::string>();
            d.config_sha256 = x.at("config_sha256").get<std::string>();
            d.davn_version = x.at("davn_version").get<std::string>();
            d.davn_commit = x.at("davn_commit").get<std::string>();
            d.model_version = x.at("model_version").get<std::int64_t>();
            d.seed = x.at("seed").get<std::uint64_t>();
            d.steps = x.at("steps").get<std::uint64_t>();
            d.uavs = x.at("uavs").get<std::int64_t>();
            d.trajectory_source = x.at("trajectory_source").get<std::string>();
            d.parameters = x.at("parameters");
            d.score = x.at("score");
            r.datasets.push_back(std::move(d));
        }
        check_record(r, source);
        return r;
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot read {}: {}", source, lower_first(e.what())));
    }
}

// --- dates -----------------------------------------------------------------------

void check_date(const std::string& date) {
    const auto bad = [&] {
        return UsageError(fmt::format("invalid --date '{}': must be a day YYYY-MM-DD", date));
    };
    if (date.size() != 10 || date[4] != '-' || date[7] != '-') throw bad();
    for (const auto k : {0, 1, 2, 3, 5, 6, 8, 9}) {
        if (date[static_cast<std::size_t>(k)] < '0' || date[static_cast<std::size_t>(k)] > '9') throw bad();
    }
    const std::chrono::year_month_day ymd{std::chrono::year(std::stoi(date.substr(0, 4))),
                                          std::chrono::month(static_cast<unsigned>(std::stoi(date.substr(5, 2)))),
                                          std::chrono::day(static_cast<unsigned>(std::stoi(date.substr(8, 2))))};
    if (!ymd.ok()) throw bad();
}

std::int64_t epoch_of(const std::string& date) {
    check_date(date);
    const std::chrono::year_month_day ymd{std::chrono::year(std::stoi(date.substr(0, 4))),
                                          std::chrono::month(static_cast<unsigned>(std::stoi(date.substr(5, 2)))),
                                          std::chrono::day(static_cast<unsigned>(std::stoi(date.substr(8, 2))))};
    return std::chrono::sys_days(ymd).time_since_epoch().count() * 86400;
}

std::optional<std::string> source_date() {
    const char* e = std::getenv("SOURCE_DATE_EPOCH");
    if (e == nullptr || *e == '\0') return std::nullopt;
    char* end = nullptr;
    const auto secs = std::strtoll(e, &end, 10);
    if (*end != '\0' || secs < 0) {
        throw UsageError(fmt::format("invalid SOURCE_DATE_EPOCH '{}': must be seconds since 1970", e));
    }
    const auto days = std::chrono::floor<std::chrono::days>(std::chrono::sys_seconds(std::chrono::seconds(secs)));
    const std::chrono::year_month_day ymd(days);
    return fmt::format("{:04}-{:02}-{:02}", static_cast<int>(ymd.year()), static_cast<unsigned>(ymd.month()),
                       static_cast<unsigned>(ymd.day()));
}

// --- gathering ----------------------------------------------------------------------

namespace {

// One dataset to release and where its inputs are.
struct Source {
    fs::path dataset, config, trace;
    std::optional<fs::path> run;
    std::string config_text;  // when there is no config file: the dataset's own
    std::string key;
    json parameters = json::object();
};

struct Gathered {
    std::vector<Source> sources;
    std::string sweep_name;
    std::vector<std::pair<fs::path, std::string>> sweep_files;  // source, name in data/sweep/
};

void require_file(const fs::path& p, const std::string& what, const fs::path& named_by) {
    std::error_code ec;
    if (!fs::exists(p, ec)) {
        throw Error(fmt::format("cannot release: {} '{}' (named by {}) is missing", what, p.string(), named_by.string()));
    }
}

void gather_index(const fs::path& index, Gathered& g) {
    const auto dir = index.parent_path();
    json j;
    std::vector<std::pair<fs::path, const char*>> sweep;  // file, what it is
    try {
        j = json::parse(read_file(index));
        if (!j.contains("datasets") || !j.at("datasets").is_array()) {
            throw Error(fmt::format("cannot release {}: it is no sweep index (no list 'datasets')", index.string()));
        }
        g.sweep_name = j.value("sweep", "");
        for (const auto& [key, what] : {std::pair{"sweep_file", "the sweep file"}, {"base_config", "the base config"}}) {
            if (j.contains(key)) sweep.emplace_back(dir / j.at(key).get<std::string>(), what);
        }
        for (const auto& d : j.at("datasets")) {
            Source s;
            s.dataset = dir / d.at("dataset").get<std::string>();
            s.config = dir / d.at("config").get<std::string>();
            s.trace = dir / d.at("trace").get<std::string>();
            s.run = dir / d.at("run").get<std::string>();
            s.key = d.at("key").get<std::string>();
            s.parameters = d.value("parameters", json::object());
            g.sources.push_back(std::move(s));
        }
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot read {}: {}", index.string(), lower_first(e.what())));
    }
    g.sweep_files.emplace_back(index, "index.json");
    for (const auto& [p, what] : sweep) {
        require_file(p, what, index);
        g.sweep_files.emplace_back(p, p.filename().string());
    }
    for (const auto& s : g.sources) {
        require_file(s.dataset, "the dataset", index);
        require_file(s.config, "the config", index);
        require_file(s.trace, "the trace", index);
        require_file(*s.run, "the run folder", index);
    }
}

// describe_file() of a file that must validate as a dataset or a trace.
json inspect_file(const fs::path& path, bool dataset) {
    auto j = describe_file(path);
    if (!j.at("violations").empty()) {
        std::string list;
        for (const auto& v : j.at("violations")) list += "\n  " + v.get<std::string>();
        throw Error(fmt::format("cannot release '{}': it does not validate:{}", path.string(), list));
    }
    // Only the layouts this build writes: verify --regenerate remakes them.
    const auto want = dataset ? formats::dataset_layout : formats::trace_layout;
    const auto is = j.at("schema_version").get<std::string>();
    if (is != want) {
        std::string again;
        if (dataset && formats::is_dataset_layout(is))
            again = fmt::format(", and this build releases {} (replay its trace again)", want);
        else if (!dataset && formats::is_trace_layout(is))
            again = fmt::format(", and this build releases {} (ingest its run again)", want);
        throw Error(fmt::format("cannot release '{}' as a {}: it is a {}{}", path.string(),
                                dataset ? "dataset" : "trace", is, again));
    }
    return j;
}

// The parameters of a sweep's index that are not the replay grid: the
// traffic parameters and the dataset seed.
bool grid_key(const std::string& key) {
    if (key == "seed") return false;
    for (const auto& info : traffic::parameter_infos()) {
        if (info.index_key == key) return false;
    }
    return true;
}

// The variant part of each dataset's name: the values of the replay grid
// (a word as it is, a number with its key's last part, a list by its place
// among the values the release has), else the trajectory source.
std::vector<std::string> variant_labels(const std::vector<Source>& sources, const std::vector<json>& infos) {
    std::map<std::string, std::vector<std::string>> values;  // grid key -> distinct values, in first-seen order
    for (const auto& s : sources) {
        for (const auto& [k, v] : s.parameters.items()) {
            if (!grid_key(k)) continue;
            auto& list = values[k];
            if (std::find(list.begin(), list.end(), v.dump()) == list.end()) list.push_back(v.dump());
        }
    }
    std::set<std::uint64_t> seeds;
    for (const auto& i : infos) seeds.insert(i.at("seed").get<std::uint64_t>());
    std::vector<std::string> out;
    for (std::size_t n = 0; n < sources.size(); ++n) {
        std::vector<std::string> parts;
        for (const auto& [k, list] : values) {
            if (list.size() < 2 || !sources[n].parameters.contains(k)) continue;
            const auto& v = sources[n].parameters.at(k);
            const auto last = k.substr(k.rfind('.') + 1);
            if (v.is_string()) parts.push_back(slug(v.get<std::string>()));
            else if (v.is_number()) parts.push_back(slug(fmt::format("{}{}", last, v.dump())));
            else {
                const auto at = std::find(list.begin(), list.end(), v.dump()) - list.begin();
                parts.push_back(fmt::format("{}{}", slug(last), at + 1));
            }
        }
        if (parts.empty()) {
            auto src = infos[n].at("trajectory_source").get<std::string>();
            if (src.starts_with("policy ")) src = src.substr(7);
            else if (src.starts_with("file ")) src = "file-" + src.substr(5, src.find(" sha256") - 5);
            parts.push_back(slug(src));
        }
        if (seeds.size() > 1) parts.push_back(fmt::format("seed{}", infos[n].at("seed").get<std::uint64_t>()));
        std::string v;
        for (const auto& p : parts) v += (v.empty() ? "" : "-") + p;
        out.push_back(v);
    }
    return out;
}

// Makes names unique by adding a short key where two are equal.
void make_unique(std::vector<std::string>& names, const std::vector<std::string>& keys) {
    std::map<std::string, int> count;
    for (const auto& n : names) ++count[n];
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (count[names[i]] > 1) names[i].append("-").append(keys[i], 0, 8);
    }
}

void copy_tree(const fs::path& from, const fs::path& to, const std::set<std::string>& skip) {
    if (const auto odd = odd_entries_below(from); !odd.empty()) {
        throw Error(fmt::format("cannot release '{}': '{}' is not a regular file (a symbolic link?); a release "
                                "copies files only",
                                from.string(), odd.front()));
    }
    for (const auto& rel : files_below(from)) {
        if (skip.contains(rel)) continue;
        fs::create_directories((to / rel).parent_path());
        fs::copy_file(from / rel, to / rel);
    }
}

} // namespace

// --- the release -------------------------------------------------------------------

namespace {

// Creators, publisher and licence go into bag-info.txt, CITATION.cff and
// JSON: one line of printable text each.
void check_text(const std::string& s) {
    if (std::any_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
        throw UsageError(fmt::format("invalid text '{}': --creator, --publisher and --license take one line without "
                                     "control characters",
                                     s));
    }
}

// What a release holds, before its bag is written: the datasets, each once,
// their traces and runs, each once, in the order the datasets name them.
struct Contents {
    Gathered g;
    std::vector<json> infos;                   // per dataset (inspect_file)
    std::map<std::string, json> trace_infos;   // by path
    std::vector<fs::path> trace_files;
    std::map<std::string, std::size_t> trace_index;  // content hash -> index
    std::vector<std::optional<fs::path>> trace_runs;
    std::vector<std::optional<traffic::Manifest>> manifests;
};

// The options checked, with the output as the folder it names.
ReleaseOptions checked_options(const ReleaseOptions& options, fs::path& archive) {
    auto o = options;
    // "rel/x/" is "rel/x": the archive goes beside the bag, never into it.
    o.output = o.output.lexically_normal();
    if (!o.output.has_filename()) o.output = o.output.parent_path();
    for (const auto* field : {&o.publisher, &o.license}) check_text(*field);
    for (const auto& c : o.creators) check_text(c);
    if (o.name.empty() || slug(o.name) != o.name) {
        throw UsageError(fmt::format("invalid --name '{}': letters, digits, '.', '-' and '_' only", o.name));
    }
    // Semantic versioning: what CITATION.cff and DataCite readers expect.
    if (!std::regex_match(o.version, std::regex(R"([0-9]+\.[0-9]+\.[0-9]+(-[0-9A-Za-z.]+)?)"))) {
        throw UsageError(fmt::format("invalid --version '{}': MAJOR.MINOR.PATCH, e.g. 1.0.0", o.version));
    }
    check_date(o.date);
    std::error_code ec;
    archive = o.output.parent_path() / fmt::format("{}-{}.tar.gz", o.name, o.version);
    for (const auto& p : o.archive ? std::vector<fs::path>{o.output, archive} : std::vector<fs::path>{o.output}) {
        if (!o.force && fs::exists(p, ec)) {
            throw Error(fmt::format("'{}' exists: a release is never written over another (--force replaces it)",
                                    p.string()));
        }
    }
    return o;
}

// The datasets of the index and those named directly, each once, with
// what inspect_file says of them and of their traces.
void gather_datasets(const ReleaseOptions& o, Contents& c) {
    auto& g = c.g;
    auto& infos = c.infos;
    auto& trace_infos = c.trace_infos;
    // What to release, and the files that made it.
    std::vector<fs::path> direct;
    std::size_t indexes = 0;
    for (const auto& in : o.inputs) {
        require_file(in, "the input", in);
        if (in.extension() != ".json") {
            direct.push_back(in);
        } else if (++indexes > 1) {
            // Its data/sweep/ holds one sweep's files.
            throw UsageError(fmt::format("cannot release '{}': a release takes one sweep's index.json; name the "
                                         "datasets of another directly",
                                         in.string()));
        } else {
            gather_index(in, g);
        }
    }
    std::map<std::string, fs::path> traces_by_hash;  // for datasets named directly
    for (const auto& t : o.traces) {
        require_file(t, "the trace", t);
        auto info = inspect_file(t, false);
        traces_by_hash[info.at("content_hash").get<std::string>()] = t;
        trace_infos[t.string()] = std::move(info);
    }
    for (auto& s : g.sources) {
        infos.push_back(inspect_file(s.dataset, true));
        // An index's traces serve datasets named directly too.
        if (!trace_infos.contains(s.trace.string()) && fs::exists(s.trace)) {
            trace_infos[s.trace.string()] = inspect_file(s.trace, false);
            traces_by_hash.emplace(trace_infos[s.trace.string()].at("content_hash").get<std::string>(), s.trace);
        }
    }
    for (const auto& d : direct) {
        auto info = inspect_file(d, true);
        Source s;
        s.dataset = d;
        const auto th = info.at("trace_content_hash").get<std::string>();
        const auto t = traces_by_hash.find(th);
        if (t == traces_by_hash.end()) {
            throw Error(fmt::format("cannot release '{}': its trace (content hash {}) is none of the --trace files",
                                    d.string(), short_digest(th)));
        }
        s.trace = t->second;
        s.config_text = info.at("config").get<std::string>();
        g.sources.push_back(std::move(s));
        infos.push_back(std::move(info));
    }
    if (g.sources.empty()) {
        throw UsageError("nothing to release: give a sweep's index.json or datasets");
    }
    // A dataset named twice (by the index and directly, or twice) is released once.
    {
        std::set<std::string> seen;
        std::size_t kept = 0;
        for (std::size_t n = 0; n < g.sources.size(); ++n) {
            if (!seen.insert(infos[n].at("content_hash").get<std::string>()).second) continue;
            if (kept != n) {
                g.sources[kept] = std::move(g.sources[n]);
                infos[kept] = std::move(infos[n]);
            }
            ++kept;
        }
        g.sources.resize(kept);
        infos.resize(kept);
    }
}

// Each trace once, with its run (the index's, or a --run whose manifest the
// trace records).
void gather_traces(const ReleaseOptions& o, Contents& c) {
    auto& g = c.g;
    auto& infos = c.infos;
    auto& trace_infos = c.trace_infos;
    auto& trace_files = c.trace_files;
    auto& trace_index = c.trace_index;
    auto& trace_runs = c.trace_runs;
    auto& manifests = c.manifests;
    // Traces and runs, each once (by content: two sweeps over the same
    // traffic share it), in the order the datasets name them.
    for (std::size_t n = 0; n < g.sources.size(); ++n) {
        const auto& s = g.sources[n];
        if (!trace_infos.contains(s.trace.string())) trace_infos[s.trace.string()] = inspect_file(s.trace, false);
        const auto& ti = trace_infos.at(s.trace.string());
        const auto key = ti.at("content_hash").get<std::string>();
        if (!trace_index.contains(key)) {
            trace_index[key] = trace_files.size();
            trace_files.push_back(s.trace);
            trace_runs.push_back(s.run);
        }
        if (ti.at("content_hash") != infos[n].at("trace_content_hash")) {
            throw Error(fmt::format("cannot release '{}': it was replayed from a trace with content hash {}, but its "
                                    "index names '{}', whose content hash is {}",
                                    s.dataset.string(), short_digest(infos[n].at("trace_content_hash").get<std::string>()),
                                    s.trace.string(), short_digest(ti.at("content_hash").get<std::string>())));
        }
    }
    // Runs of directly named datasets: by the manifest their trace records.
    std::map<std::string, fs::path> runs_by_manifest;
    for (const auto& r : o.runs) {
        require_file(r / "manifest.json", "the run manifest", r);
        runs_by_manifest[sha256_file(r / "manifest.json")] = r;
    }
    manifests.resize(trace_files.size());
    for (std::size_t t = 0; t < trace_files.size(); ++t) {
        const auto& ti = trace_infos.at(trace_files[t].string());
        const auto want = ti.at("manifest_sha256").get<std::string>();
        if (!trace_runs[t] && runs_by_manifest.contains(want)) trace_runs[t] = runs_by_manifest.at(want);
        if (!trace_runs[t]) continue;
        manifests[t] = traffic::read_manifest(*trace_runs[t]);
        if (sha256_file(*trace_runs[t] / "manifest.json") != want) {
            throw Error(fmt::format("cannot release: trace '{}' was not ingested from run '{}' (its manifest sha256 "
                                    "differs)",
                                    trace_files[t].string(), trace_runs[t]->string()));
        }
    }
}

// The release's record: every file's name and what it holds.
ReleaseRecord make_record(const ReleaseOptions& o, const Contents& c) {
    const auto& g = c.g;
    const auto& infos = c.infos;
    const auto& trace_infos = c.trace_infos;
    const auto& trace_files = c.trace_files;
    const auto& trace_index = c.trace_index;
    const auto& manifests = c.manifests;
    // Names.
    std::set<std::string> varying;
    {
        std::map<std::string, std::set<std::string>> seen;  // parameter -> its values' texts
        for (const auto& m : manifests) {
            if (!m) continue;
            seen["scenario"].insert(m->inputs.scenario_name);
            traffic::for_each_parameter_of(
                [&](const traffic::ParameterInfo& info, const auto& v) {
                    seen[std::string(info.name)].insert(traffic::value_text(v));
                },
                m->inputs.parameters);
        }
        for (const auto& [k, v] : seen) {
            if (v.size() > 1) varying.insert(k);
        }
    }
    std::vector<std::string> trace_names, trace_keys;
    for (std::size_t t = 0; t < trace_files.size(); ++t) {
        const auto& ti = trace_infos.at(trace_files[t].string());
        if (manifests[t]) trace_names.push_back(traffic::run_label(manifests[t]->inputs.parameters, varying, manifests[t]->inputs.scenario_name));
        else if (ti.contains("traffic")) trace_names.push_back(traffic::run_label(traffic::parameters_from_json(ti.at("traffic")), varying));
        else trace_names.push_back(fmt::format("trace{}", t + 1));
        trace_keys.push_back(ti.at("content_hash").get<std::string>());
    }
    make_unique(trace_names, trace_keys);
    const auto variants = variant_labels(g.sources, infos);
    std::vector<std::string> dataset_names, dataset_keys;
    for (std::size_t n = 0; n < g.sources.size(); ++n) {
        const auto t = trace_index.at(trace_infos.at(g.sources[n].trace.string()).at("content_hash").get<std::string>());
        dataset_names.push_back(trace_names[t] + "-" + variants[n]);
        dataset_keys.push_back(infos[n].at("content_hash").get<std::string>());
    }
    make_unique(dataset_names, dataset_keys);

    // The record.
    ReleaseRecord rec;
    rec.name = o.name;
    rec.version = o.version;
    rec.date = o.date;
    rec.creators = o.creators.empty() ? std::vector<std::string>{"davn"} : o.creators;
    rec.publisher = o.publisher.empty() ? rec.creators.front() : o.publisher;
    rec.license = o.license;
    rec.davn_version = std::string(version());
    rec.davn_commit = std::string(git_commit());
    rec.sweep_name = g.sweep_name;
    for (const auto& [src, name] : g.sweep_files) rec.sweep_files.push_back("data/sweep/" + name);
    for (std::size_t t = 0; t < trace_files.size(); ++t) {
        const auto& ti = trace_infos.at(trace_files[t].string());
        TraceRecord tr;
        tr.name = trace_names[t];
        tr.content_hash = trace_keys[t];
        tr.steps = ti.at("steps").get<std::uint64_t>();
        tr.records = ti.at("records").get<std::uint64_t>();
        tr.vehicles = ti.at("vehicles").get<std::uint64_t>();
        if (manifests[t]) {
            tr.run = trace_names[t];
            RunRecord rr;
            rr.name = trace_names[t];
            rr.job = manifests[t]->job;
            rr.inputs = manifests[t]->inputs;
            rr.fcd = o.fcd;
            rec.runs.push_back(rr);
        }
        rec.traces.push_back(tr);
    }
    for (std::size_t n = 0; n < g.sources.size(); ++n) {
        const auto& i = infos[n];
        DatasetRecord d;
        d.name = dataset_names[n];
        d.key = g.sources[n].key;
        d.trace = trace_names[trace_index.at(trace_infos.at(g.sources[n].trace.string()).at("content_hash").get<std::string>())];
        d.content_hash = i.at("content_hash").get<std::string>();
        d.config_sha256 = i.at("config_sha256").get<std::string>();
        d.davn_version = i.at("davn_version").get<std::string>();
        d.davn_commit = i.at("davn_commit").get<std::string>();
        d.model_version = i.at("model_version").get<std::int64_t>();
        d.seed = i.at("seed").get<std::uint64_t>();
        d.steps = i.at("steps").get<std::uint64_t>();
        d.uavs = i.at("uavs").get<std::int64_t>();
        d.trajectory_source = i.at("trajectory_source").get<std::string>();
        d.parameters = g.sources[n].parameters;
        d.score = i.at("score");
        d.score["dataset"] = fs::path(dataset_path(d)).filename().string();  // its name in the bag
        rec.datasets.push_back(std::move(d));
    }
    return rec;
}

// Stages the bag's files in `bag`: traces compressed, runs, datasets and
// configs, the sweep's files, the record and the tag files.
void write_bag(const ReleaseOptions& o, const Contents& c, const ReleaseRecord& rec, const fs::path& bag) {
    const auto& g = c.g;
    const auto& trace_files = c.trace_files;
    const auto& trace_runs = c.trace_runs;
    const auto& manifests = c.manifests;
    const auto data = bag / "data";
    for (const char* d : {"datasets", "configs", "traces", "runs"}) fs::create_directories(data / d);
    for (std::size_t t = 0; t < trace_files.size(); ++t) {
        const auto& tr = rec.traces[t];
        log("release: {} <- {}", trace_path(tr), trace_files[t].string());
        const auto to = bag / trace_path(tr);
        // The trace is stored compressed: the content hash does not depend on filters.
        formats::read_isolated(trace_files[t], [&] {
            formats::h5::repack(trace_files[t], to, 6);
            const auto repacked = formats::canonical_hash(to);
            if (repacked != tr.content_hash) {
                throw Error(fmt::format("cannot release '{}': its repacked copy hashes to {}, not {}",
                                        trace_files[t].string(), short_digest(repacked), short_digest(tr.content_hash)));
            }
            return std::string();
        });
        if (manifests[t]) {
            copy_tree(*trace_runs[t], bag / run_path(*rec.run_of(tr)),
                      o.fcd ? std::set<std::string>{} : std::set<std::string>{"fcd.xml.gz"});
        }
    }
    for (std::size_t n = 0; n < g.sources.size(); ++n) {
        const auto& s = g.sources[n];
        const auto& d = rec.datasets[n];
        fs::copy_file(s.dataset, bag / dataset_path(d));
        if (s.config.empty()) write_file(bag / config_path(d), s.config_text);
        else fs::copy_file(s.config, bag / config_path(d));
    }
    if (!g.sweep_files.empty()) {
        fs::create_directories(data / "sweep");
        for (const auto& [src, name] : g.sweep_files) fs::copy_file(src, data / "sweep" / name);
    }
    write_file(data / "release.json", to_json(rec).dump(2) + "\n");

    finish_bag(bag, bag_info(rec), [&] { return tag_files(rec, bag); });
    // Modes from no one's umask or source files: the archive stores them.
    for (const auto& e : fs::recursive_directory_iterator(bag)) {
        fs::permissions(e.path(), e.is_directory() ? fs::perms(0755) : fs::perms(0644));
    }
    fs::permissions(bag, fs::perms(0755));
}

} // namespace

ReleaseResult make_release(const ReleaseOptions& options) {
    fs::path archive;
    const auto o = checked_options(options, archive);
    Contents c;
    gather_datasets(o, c);
    gather_traces(o, c);
    const auto rec = make_record(o, c);
    // The bag, staged under a temporary name beside it (its folder made if need be).
    if (o.output.has_parent_path()) fs::create_directories(o.output.parent_path());
    AtomicOutput out(o.output, o.force, AtomicOutput::Kind::directory);
    const auto& bag = out.temp_path();
    write_bag(o, c, rec, bag);
    ReleaseResult result;
    for (const auto& p : files_below(bag)) {
        ++result.files;
        if (p.starts_with("data/")) result.payload_bytes += fs::file_size(bag / p);
    }
    out.commit();
    result.bag = o.output;
    result.record = rec;
    if (o.archive) {
        write_archive(o.output, archive, fmt::format("{}-{}", rec.name, rec.version), epoch_of(rec.date), o.force);
        result.archive = archive;
    }
    return result;
}

} // namespace davn::release
