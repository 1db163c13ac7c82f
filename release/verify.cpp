// SPDX-License-Identifier: MIT
#include "release/verify.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/process.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "common/version.hpp"
#include "formats/dataset.hpp"
#include "formats/trace.hpp"
#include "pipeline/config.hpp"
#include "release/bag.hpp"
#include "release/describe.hpp"
#include "release/metadata.hpp"
#include "release/release.hpp"
#include "traffic/manifest.hpp"
#include "traffic/run.hpp"
#include "traffic/scenario.hpp"
#include "traffic/sumo.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <unistd.h>

namespace davn::release {

namespace fs = std::filesystem;
using json = nlohmann::json;

bool VerifyResult::ok() const {
    return std::all_of(findings.begin(), findings.end(), [](const Finding& f) { return f.status == "ok"; });
}

namespace {

// Whether a dataset's effective config (its `config` text) has every key a
// config file sets, with its value: a sweep's config holds only those, and
// the trace's scenario gave the rest (pipeline/scenario.hpp).
bool agrees(const pipeline::Config& file, const std::string& effective_text) {
    const auto effective = pipeline::parse_config(effective_text, "the dataset's config");
    if (file.seed != effective.seed) return false;
    for (const auto& s : file.set_at)
        if (pipeline::value_text(file, s.key) != pipeline::value_text(effective, s.key)) return false;
    return true;
}


class Findings {
public:
    Findings(VerifyResult& r, const std::function<void(const Finding&)>& report) : m_r(r), m_report(report) {}
    void add(std::string status, std::string what, std::string detail) {
        m_r.findings.push_back({std::move(status), std::move(what), std::move(detail)});
        m_report(m_r.findings.back());
    }
    void ok(std::string what, std::string detail) { add("ok", std::move(what), std::move(detail)); }
    void mismatch(std::string what, std::string detail) { add("MISMATCH", std::move(what), std::move(detail)); }

private:
    VerifyResult& m_r;
    const std::function<void(const Finding&)>& m_report;
};


// A folder for regenerated files, removed unless something differed.
struct WorkDir {
    fs::path path;
    bool keep = false;
    WorkDir() {
        const auto base = fs::temp_directory_path();
        for (int i = 0;; ++i) {
            path = base / fmt::format("davn-verify-{}-{}", ::getpid(), i);
            std::error_code ec;
            if (fs::create_directory(path, ec)) break;
            if (i > 1000) throw Error(fmt::format("cannot make a work folder under {}", base.string()));
        }
    }
    ~WorkDir() {
        std::error_code ec;
        if (!keep) fs::remove_all(path, ec);
    }
};

// The file described, or nothing when it cannot be read or does not
// validate (then a finding says why).
std::optional<json> described(const fs::path& bag, const std::string& path, Findings& out) {
    json j;
    try {
        j = describe_file(bag / path);
    } catch (const Error& e) {
        out.mismatch(path, fmt::format("cannot be read: {}", e.what()));
        return std::nullopt;
    }
    if (!j.at("violations").empty()) {
        out.mismatch(path, fmt::format("does not validate: {}", j.at("violations").front().get<std::string>()));
        return std::nullopt;
    }
    return j;
}

// A value as text, the way config_values() gives a config's: numbers in
// shortest form, strings bare, lists in brackets.
std::string json_text(const json& v) {
    if (v.is_number()) return fmt::format("{}", v.get<double>());
    if (v.is_string()) return v.get<std::string>();
    if (v.is_array()) {
        std::string s = "[";
        for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_text(v[i]);
        return s + "]";
    }
    return v.dump();
}

// What the record says of a file, against what the file says.
void compare(std::vector<std::string>& wrong, const char* field, const json& recorded, const json& found) {
    if (json_text(recorded) != json_text(found)) {
        wrong.push_back(fmt::format("{} {} where data/release.json says {}", field, json_text(found),
                                    json_text(recorded)));
    }
}

void report(Findings& out, const std::string& path, const std::vector<std::string>& wrong, const std::string& ok) {
    if (wrong.empty()) {
        out.ok(path, ok);
        return;
    }
    std::string all;
    for (const auto& w : wrong) all += (all.empty() ? "" : "; ") + w;
    out.mismatch(path, all);
}

// The content checks of the files the release record names, and of the
// payload against the record: every file under data/ must be one it
// accounts for. `reported` holds the paths the bag check already named.
void check_contents(const fs::path& bag, const ReleaseRecord& rec, const std::set<std::string>& reported,
                    const std::map<std::string, std::string>& digests, Findings& out) {
    // The bag check read every file once; its digests serve again here.
    auto digest_of = [&](const std::string& path) {
        const auto it = digests.find(path);
        return it != digests.end() ? it->second : sha256_file(bag / path);
    };
    std::set<std::string> claimed{"data/release.json"};
    auto present = [&](const std::string& path) {
        claimed.insert(path);
        std::error_code ec;
        if (fs::is_regular_file(bag / path, ec)) return true;
        if (!reported.contains(path)) out.add("MISSING", path, "named by data/release.json");
        return false;
    };
    for (const auto& f : rec.sweep_files) present(f);

    std::map<std::string, json> traces;  // name -> described
    for (const auto& t : rec.traces) {
        const auto path = trace_path(t);
        if (!present(path)) continue;
        const auto described_file = described(bag, path, out);
        if (!described_file) continue;
        const auto& j = *described_file;
        const auto layout = j.at("schema_version").get<std::string>();
        if (!formats::is_trace_layout(layout)) {
            out.mismatch(path, fmt::format("is a {}, not a trace", j.at("schema_version").get<std::string>()));
            continue;
        }
        traces[t.name] = j;
        std::vector<std::string> wrong;
        compare(wrong, "content hash", t.content_hash, j.at("content_hash"));
        compare(wrong, "steps", t.steps, j.at("steps"));
        compare(wrong, "records", t.records, j.at("records"));
        compare(wrong, "vehicles", t.vehicles, j.at("vehicles"));
        const auto* run = rec.run_of(t);
        if (run) {
            // The trace proves its run's manifest (manifest_sha256, under
            // provenance_sha256); the manifest proves every file of the run.
            const auto manifest = run_path(*run) + "/manifest.json";
            if (present(manifest)) {
                if (const auto h = digest_of(manifest); h != j.at("manifest_sha256")) {
                    wrong.push_back(fmt::format("ingested from a run whose manifest has sha256 {}, but {} has {}",
                                                short_digest(j.at("manifest_sha256").get<std::string>()), manifest,
                                                short_digest(h)));
                }
            }
            if (!j.contains("traffic")) {
                wrong.push_back(fmt::format("records no traffic run, but data/release.json gives it run {}", run->name));
            } else {
                compare(wrong, "traffic", traffic::parameters_json(run->inputs.parameters), j.at("traffic"));
            }
        }
        report(out, path, wrong, fmt::format("{}, content hash {}", layout, short_digest(t.content_hash)));
    }

    for (const auto& run : rec.runs) {
        const auto dir = run_path(run);
        std::error_code ec;
        if (!fs::is_regular_file(bag / dir / "manifest.json", ec)) {
            present(dir + "/manifest.json");
            continue;
        }
        claimed.insert(dir + "/manifest.json");
        std::vector<std::string> wrong;
        try {
            const auto m = traffic::read_manifest(bag / dir);
            if (m.job != run.job || traffic::job_key(m.inputs) != run.job) {
                wrong.push_back(fmt::format("its manifest is of job {}, data/release.json says {}", short_digest(m.job),
                                            short_digest(run.job)));
            }
            compare(wrong, "parameters", traffic::parameters_json(run.inputs.parameters), traffic::parameters_json(m.inputs.parameters));
            compare(wrong, "SUMO", run.inputs.sumo_version, m.inputs.sumo_version);
            compare(wrong, "scenario hash", run.inputs.scenario_sha256, m.inputs.scenario_sha256);
            for (const auto& [file, digest] : m.files) {
                const auto path = dir + "/" + file;
                if (file == "fcd.xml.gz" && !run.fcd) continue;  // released --no-fcd
                if (!present(path)) continue;
                if (const auto h = digest_of(path); h != digest) {
                    out.mismatch(path, fmt::format("sha256 {} where the run's manifest says {}", short_digest(h),
                                                   short_digest(digest)));
                }
            }
            const auto scenario = bag / dir / "scenario";
            if (fs::is_directory(scenario, ec)) {
                const auto h = m.format == traffic::manifest_format ? traffic::load_scenario(scenario).sha256
                                                                    : traffic::legacy_ring_hash(scenario);
                if (h != run.inputs.scenario_sha256) {
                    wrong.push_back(fmt::format("its scenario hashes to {}, the run recorded {}", short_digest(h),
                                                short_digest(run.inputs.scenario_sha256)));
                }
            }
        } catch (const Error& e) {
            wrong.push_back(e.what());
        }
        report(out, dir, wrong, "the run's manifest, files and scenario match");
    }

    for (const auto& d : rec.datasets) {
        const auto path = dataset_path(d);
        const bool has_config = present(config_path(d));
        if (!present(path) || !has_config) continue;
        const auto described_file = described(bag, path, out);
        if (!described_file) continue;
        const auto& j = *described_file;
        // A dataset of any layout this build reads (a release of an older davn).
        if (!formats::is_dataset_layout(j.at("schema_version").get<std::string>())) {
            out.mismatch(path, fmt::format("is a {}, not a dataset", j.at("schema_version").get<std::string>()));
            continue;
        }
        std::vector<std::string> wrong;
        compare(wrong, "content hash", d.content_hash, j.at("content_hash"));
        compare(wrong, "config sha256", d.config_sha256, j.at("config_sha256"));
        compare(wrong, "model version", d.model_version, j.at("model_version"));
        compare(wrong, "seed", d.seed, j.at("seed"));
        compare(wrong, "steps", d.steps, j.at("steps"));
        compare(wrong, "UAVs", d.uavs, j.at("uavs"));
        compare(wrong, "trajectory source", d.trajectory_source, j.at("trajectory_source"));
        compare(wrong, "davn version", d.davn_version, j.at("davn_version"));
        compare(wrong, "davn commit", d.davn_commit, j.at("davn_commit"));
        const auto t = traces.find(d.trace);
        if (t != traces.end() && j.at("trace_content_hash") != t->second.at("content_hash")) {
            wrong.push_back(fmt::format("replayed from a trace with content hash {}, but {} has {}",
                                        short_digest(j.at("trace_content_hash").get<std::string>()),
                                        trace_path(rec.trace(d.trace)),
                                        short_digest(t->second.at("content_hash").get<std::string>())));
        }
        try {
            // The dataset's own text (a sweep's config file is), or a config
            // file that normalises to it with this build.
            const auto text = read_file(bag / config_path(d));
            if (sha256_hex(text) != j.at("config_sha256") &&
                !agrees(pipeline::load_config(bag / config_path(d)), j.at("config").get<std::string>())) {
                wrong.push_back(fmt::format("made with another config than {}", config_path(d)));
            }
            // The parameters the record gives the dataset (a sweep's index):
            // config keys against the config, traffic against the trace.
            const auto values = config_values(text);
            const json traffic = t != traces.end() ? t->second.value("traffic", json()) : json();
            // The trace's parameters as the record writes them (a sweep's index).
            std::map<std::string, std::pair<std::string, std::string>> traffic_values;  // index key -> (json key, text)
            if (traffic.is_object()) {
                const auto p = traffic::parameters_from_json(traffic);
                traffic::for_each_parameter(
                    [&](const traffic::ParameterInfo& info, const auto& v) {
                        traffic_values[std::string(info.index_key)] = {std::string(info.json_key),
                                                                       traffic::value_text(v)};
                    },
                    p);
            }
            for (const auto& [k, v] : d.parameters.items()) {
                if (const auto c = values.find(k); c != values.end()) {
                    if (json_text(v) != c->second) {
                        wrong.push_back(fmt::format("data/release.json gives {} = {}, its config {}", k, json_text(v),
                                                    c->second));
                    }
                } else if (const auto tv = traffic_values.find(k); tv != traffic_values.end()) {
                    if (json_text(v) != tv->second.second) {
                        wrong.push_back(fmt::format("data/release.json gives {} = {}, its trace {} = {}", k,
                                                    json_text(v), tv->second.first,
                                                    json_text(traffic.at(tv->second.first))));
                    }
                }
            }
        } catch (const Error& e) {
            wrong.push_back(fmt::format("its config {} cannot be read: {}", config_path(d), e.what()));
        }
        report(out, path, wrong, fmt::format("{}, content hash {}, trace and config match",
                                             j.at("schema_version").get<std::string>(), short_digest(d.content_hash)));
    }

    for (const auto& f : files_below(bag / "data")) {
        const auto path = "data/" + f;
        const bool in_run = std::any_of(rec.runs.begin(), rec.runs.end(),
                                        [&](const RunRecord& r) { return path.starts_with(run_path(r) + "/"); });
        if (claimed.contains(path) || reported.contains(path)) continue;
        out.add("EXTRA", path, in_run ? "in no run's manifest" : "not named by data/release.json");
    }
}

// The tag files and bag-info.txt say what the record and payload say: they
// are made from them, so they are made again and compared.
void check_tags(const fs::path& bag, const ReleaseRecord& rec, Findings& out) {
    for (const auto& [name, text] : tag_files(rec, bag)) {
        std::error_code ec;
        if (!fs::is_regular_file(bag / name, ec)) continue;  // the bag check names it
        if (read_file(bag / name) != text) {
            out.mismatch(name, "differs from what data/release.json and the payload give (edited after release?)");
        }
    }
    const auto info = read_bag_info(bag);
    for (const auto& [k, v] : bag_info(rec)) {
        const auto it = std::find_if(info.begin(), info.end(), [&](const auto& f) { return f.first == k; });
        if (it == info.end() || it->second != v) {
            out.mismatch("bag-info.txt", fmt::format("{} is '{}', data/release.json gives '{}'", k,
                                                     it == info.end() ? "" : it->second, v));
        }
    }
}

struct Job {
    GraphJob graph;
    std::string label;
    fs::path log;
};

Job davn_job(const fs::path& davn, std::vector<std::string> args, const fs::path& log, std::string label,
             std::vector<std::size_t> depends = {}) {
    Job j;
    j.graph.command.program = davn;
    j.graph.command.args = std::move(args);
    j.graph.command.stdout_file = j.graph.command.stderr_file = log;
    j.graph.depends = std::move(depends);
    j.label = std::move(label);
    j.log = log;
    return j;
}

// Runs the jobs; a failed one is a finding with its log's end.
std::vector<JobState> run_jobs(std::vector<Job>& jobs, const VerifyOptions& o, const std::string& label,
                               Findings& out) {
    std::vector<GraphJob> graph;
    for (const auto& j : jobs) graph.push_back(j.graph);
    Progress progress(label, static_cast<double>(jobs.size()), "jobs");
    std::size_t done = 0;
    auto state = run_graph(graph, o.jobs, [&](std::size_t i, const ExitStatus& status) {
        if (o.progress) progress.update(static_cast<double>(++done));
        if (!status.ok()) {
            std::string tail;
            for (const auto& l : last_lines(jobs[i].log, 3)) tail += (tail.empty() ? "" : " / ") + l;
            out.mismatch(jobs[i].label, fmt::format("could not be regenerated ({}): {}", status.text(), tail));
        }
        return status.ok();
    });
    if (o.progress) progress.finish();
    return state;
}

bool same_build(const DatasetRecord& d) { return d.davn_version == version() && d.davn_commit == git_commit(); }

void regenerate_from_traces(const fs::path& bag, const ReleaseRecord& rec, const VerifyOptions& o, WorkDir& work,
                            Findings& out) {
    std::vector<Job> jobs;
    for (const auto& d : rec.datasets) {
        jobs.push_back(davn_job(o.davn_binary,
                                {"replay", (bag / trace_path(rec.trace(d.trace))).string(), "--config",
                                 (bag / config_path(d)).string(), "-o", (work.path / (d.name + ".h5")).string(), "-q"},
                                work.path / (d.name + ".log"), dataset_path(d)));
    }
    const auto state = run_jobs(jobs, o, "verify: replay", out);
    for (std::size_t n = 0; n < rec.datasets.size(); ++n) {
        if (state[n] != JobState::ok) {
            work.keep = true;
            continue;
        }
        const auto& d = rec.datasets[n];
        const auto made = work.path / (d.name + ".h5");
        if (same_build(d)) {
            if (sha256_file(made) == sha256_file(bag / dataset_path(d))) {
                out.ok(dataset_path(d), "regenerated from its trace and config: the same bytes (same davn build)");
            } else {
                work.keep = true;
                out.mismatch(dataset_path(d), fmt::format("regenerated from its trace and config by the same davn "
                                                          "build, but the bytes differ (kept: {})",
                                                          made.string()));
            }
            continue;
        }
        const auto j = describe_file(made);
        const auto found = j.value("content_hash", std::string());
        if (found == d.content_hash) {
            out.ok(dataset_path(d), fmt::format("regenerated from its trace and config: the same content hash (made "
                                                "by davn {} ({}), this is {} ({}))",
                                                d.davn_version, d.davn_commit, version(), git_commit()));
        } else {
            work.keep = true;
            out.mismatch(dataset_path(d),
                         fmt::format("regenerated with content hash {}, the release has {} (made by davn {} ({}) with "
                                     "model version {}, this is {} ({}); kept: {})",
                                     short_digest(found), short_digest(d.content_hash), d.davn_version, d.davn_commit,
                                     d.model_version, version(), git_commit(), made.string()));
        }
    }
}

// A run made again under the frozen clock is the same bytes, its
// manifest aside (that names its own command line): every file the
// release's manifest lists is compared. Runs from before the frozen clock
// (no "clock" in their manifest) differ in SUMO's dates, and runs made
// another way (another job key: SUMO compressed its FCD before v4), so
// only their traces' content hashes are compared.
void check_run_files(const fs::path& bag, const RunRecord& run, const fs::path& again, WorkDir& work, Findings& out) {
    const auto released = traffic::read_manifest(bag / run_path(run));
    const auto made = traffic::read_manifest(again);
    if (released.clock.empty() || released.job != made.job) {
        out.ok(run_path(run), released.clock.empty()
                                  ? "made before SUMO's clock was frozen: its files are not compared byte for byte"
                                  : fmt::format("made another way (job {} here, {} in the release): its files are "
                                                "not compared byte for byte",
                                                short_digest(made.job), short_digest(released.job)));
        return;
    }
    std::vector<std::string> differ;
    for (const auto& [file, digest] : released.files) {
        const auto f = made.files.find(file);
        if (f == made.files.end() || f->second != digest) differ.push_back(file);
    }
    if (differ.empty() && made.files.size() == released.files.size()) {
        out.ok(run_path(run), fmt::format("regenerated from scratch: its {} files the same bytes, the manifest aside",
                                          released.files.size()));
    } else {
        work.keep = true;
        out.mismatch(run_path(run), fmt::format("regenerated from scratch: {} differ{} (kept under {})",
                                                differ.empty() ? std::string("the file lists")
                                                               : fmt::format("{}", fmt::join(differ, ", ")),
                                                differ.size() == 1 ? "s" : "", again.string()));
    }
}

void regenerate_from_scratch(const fs::path& bag, const ReleaseRecord& rec, const VerifyOptions& o, WorkDir& work,
                             Findings& out) {
    const auto installed = traffic::sumo_version();
    bool other = false;
    for (const auto& run : rec.runs) {
        if (run.inputs.sumo_version != installed) {
            other = true;
            out.add(o.allow_other_sumo ? "ok" : "MISMATCH", "sumo",
                    fmt::format("{} was made with '{}', this machine has '{}'{}", run_path(run), run.inputs.sumo_version,
                                installed,
                                o.allow_other_sumo ? " (--allow-other-sumo: regenerating anyway)"
                                                   : "; traffic would differ (--allow-other-sumo regenerates anyway)"));
        }
    }
    if (other && !o.allow_other_sumo) return;
    std::vector<Job> jobs;
    std::map<std::string, std::size_t> ingest_of;  // trace name -> its ingest job
    for (const auto& t : rec.traces) {
        const auto* run = rec.run_of(t);
        if (run == nullptr) {
            out.mismatch(trace_path(t), "cannot be regenerated from scratch: it came from no davn traffic run");
            continue;
        }
        const auto& p = run->inputs.parameters;
        const auto run_dir = work.path / "runs" / run->name;
        fs::create_directories(run_dir.parent_path());
        fs::create_directories(work.path / "traces");
        std::vector<std::string> args{"traffic"};
        for (auto& a : traffic::command_args(p)) args.push_back(std::move(a));
        args.insert(args.end(), {"--scenario", (bag / run_path(*run) / "scenario").string(), "-o", run_dir.string()});
        jobs.push_back(davn_job(o.davn_binary, args, work.path / ("traffic-" + run->name + ".log"), run_path(*run)));
        jobs.push_back(davn_job(o.davn_binary,
                                {"ingest", run_dir.string(), "-o", (work.path / "traces" / (t.name + ".h5")).string()},
                                work.path / ("ingest-" + t.name + ".log"), trace_path(t), {jobs.size() - 1}));
        ingest_of[t.name] = jobs.size() - 1;
    }
    std::vector<std::size_t> replay_job(rec.datasets.size(), static_cast<std::size_t>(-1));
    fs::create_directories(work.path / "datasets");
    for (std::size_t n = 0; n < rec.datasets.size(); ++n) {
        const auto& d = rec.datasets[n];
        const auto it = ingest_of.find(d.trace);
        if (it == ingest_of.end()) continue;
        replay_job[n] = jobs.size();
        jobs.push_back(davn_job(o.davn_binary,
                                {"replay", (work.path / "traces" / (d.trace + ".h5")).string(), "--config",
                                 (bag / config_path(d)).string(), "-o",
                                 (work.path / "datasets" / (d.name + ".h5")).string(), "-q"},
                                work.path / ("replay-" + d.name + ".log"), dataset_path(d), {it->second}));
    }
    const auto state = run_jobs(jobs, o, "verify: from scratch", out);
    for (const auto& t : rec.traces) {
        const auto it = ingest_of.find(t.name);
        if (it != ingest_of.end() && state[it->second - 1] == JobState::ok) {
            check_run_files(bag, *rec.run_of(t), work.path / "runs" / rec.run_of(t)->name, work, out);
        }
        if (it == ingest_of.end() || state[it->second] != JobState::ok) {
            work.keep = true;
            continue;
        }
        const auto j = describe_file(work.path / "traces" / (t.name + ".h5"));
        const auto found = j.value("content_hash", std::string());
        if (found == t.content_hash) {
            out.ok(trace_path(t), fmt::format("regenerated from scratch (SUMO, ingest): the same content hash {}",
                                              short_digest(found)));
        } else {
            work.keep = true;
            out.mismatch(trace_path(t), fmt::format("regenerated from scratch with content hash {}, the release has {} "
                                                    "(kept under {})",
                                                    short_digest(found), short_digest(t.content_hash), work.path.string()));
        }
    }
    for (std::size_t n = 0; n < rec.datasets.size(); ++n) {
        if (replay_job[n] == static_cast<std::size_t>(-1) || state[replay_job[n]] != JobState::ok) continue;
        const auto& d = rec.datasets[n];
        const auto j = describe_file(work.path / "datasets" / (d.name + ".h5"));
        const auto found = j.value("content_hash", std::string());
        if (found == d.content_hash) {
            out.ok(dataset_path(d), fmt::format("regenerated from scratch: the same content hash {}", short_digest(found)));
        } else {
            work.keep = true;
            out.mismatch(dataset_path(d), fmt::format("regenerated from scratch with content hash {}, the release has "
                                                      "{} (kept under {})",
                                                      short_digest(found), short_digest(d.content_hash),
                                                      work.path.string()));
        }
    }
}

} // namespace

VerifyResult verify(const VerifyOptions& o, const std::function<void(const Finding&)>& report) {
    VerifyResult result;
    Findings out(result, report);
    const auto bag_check = check_bag(o.bag);
    for (const auto& p : bag_check.problems) out.mismatch("bag", p);
    for (const auto& f : bag_check.files) out.add(f.status, f.path, f.detail);

    const auto record_path = o.bag / "data" / "release.json";
    std::error_code ec;
    if (!fs::exists(record_path, ec)) {
        out.add("MISSING", "data/release.json", "the release record: the files cannot be checked against it");
        return result;
    }
    const auto rec = release_from_json(read_file(record_path), record_path.string());
    std::set<std::string> reported;
    std::map<std::string, std::string> digests;
    for (const auto& f : bag_check.files) {
        if (f.status != "ok") reported.insert(f.path);
        if (!f.sha256.empty()) digests[f.path] = f.sha256;
    }
    check_contents(o.bag, rec, reported, digests, out);
    if (result.ok()) check_tags(o.bag, rec, out);
    if (o.regenerate == Regenerate::none) return result;
    if (!result.ok()) {
        out.mismatch("bag", "not regenerated: the bag's files do not check");
        return result;
    }
    WorkDir work;
    if (o.regenerate == Regenerate::traces) regenerate_from_traces(o.bag, rec, o, work, out);
    else regenerate_from_scratch(o.bag, rec, o, work, out);
    return result;
}

} // namespace davn::release
