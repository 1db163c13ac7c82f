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
#include "release/release.hpp"
#include "traffic/scenario.hpp"
#include "traffic/sumo.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <unistd.h>

namespace davn::release {

namespace fs = std::filesystem;
using json = nlohmann::json;

bool VerifyResult::ok() const {
    return std::all_of(findings.begin(), findings.end(), [](const Finding& f) { return f.status == "ok"; });
}

namespace {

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

std::string short_hash(const std::string& h) { return h.substr(0, 16); }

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

// The content checks of the files the release record names.
void check_contents(const fs::path& bag, const ReleaseRecord& rec, Findings& out) {
    std::map<std::string, std::string> trace_hash;  // name -> content hash found
    for (const auto& t : rec.traces) {
        const auto path = trace_path(t);
        std::error_code ec;
        if (!fs::exists(bag / path, ec)) continue;  // reported by the bag check
        const auto described_file = described(bag, path, out);
        if (!described_file) continue;
        const auto& j = *described_file;
        const auto found = j.at("content_hash").get<std::string>();
        trace_hash[t.name] = found;
        if (j.at("schema_version") != formats::trace_layout) {
            out.mismatch(path, fmt::format("is a {}, not a trace", j.at("schema_version").get<std::string>()));
        } else if (found != t.content_hash) {
            out.mismatch(path, fmt::format("content hash {}, the release records {}", short_hash(found),
                                           short_hash(t.content_hash)));
        } else {
            out.ok(path, fmt::format("{}, content hash {}", formats::trace_layout, short_hash(found)));
        }
        if (const auto* run = rec.run_of(t)) {
            const auto scenario = bag / run_path(*run) / "scenario";
            if (!fs::is_directory(scenario, ec)) {
                out.add("MISSING", run_path(*run) + "/scenario", "the run's scenario folder");
            } else if (const auto h = traffic::scenario_hash(scenario); h != run->inputs.scenario_sha256) {
                out.mismatch(run_path(*run) + "/scenario",
                             fmt::format("hashes to {}, the run recorded {}", short_hash(h),
                                         short_hash(run->inputs.scenario_sha256)));
            }
        }
    }
    for (const auto& d : rec.datasets) {
        const auto path = dataset_path(d);
        std::error_code ec;
        if (!fs::exists(bag / path, ec) || !fs::exists(bag / config_path(d), ec)) continue;
        const auto described_file = described(bag, path, out);
        if (!described_file) continue;
        const auto& j = *described_file;
        if (j.at("schema_version") != formats::dataset_layout) {
            out.mismatch(path, fmt::format("is a {}, not a dataset", j.at("schema_version").get<std::string>()));
            continue;
        }
        std::vector<std::string> wrong;
        const auto found = j.at("content_hash").get<std::string>();
        if (found != d.content_hash) {
            wrong.push_back(fmt::format("content hash {}, the release records {}", short_hash(found),
                                        short_hash(d.content_hash)));
        }
        const auto t = trace_hash.find(d.trace);
        if (t != trace_hash.end() && j.at("trace_content_hash") != t->second) {
            wrong.push_back(fmt::format("replayed from a trace with content hash {}, but {} has {}",
                                        short_hash(j.at("trace_content_hash").get<std::string>()),
                                        trace_path(rec.trace(d.trace)), short_hash(t->second)));
        }
        try {
            const auto text = pipeline::normalised_text(pipeline::load_config(bag / config_path(d)));
            if (sha256_hex(text) != j.at("config_sha256")) {
                wrong.push_back(fmt::format("made with another config than {}", config_path(d)));
            }
        } catch (const Error& e) {
            wrong.push_back(fmt::format("its config {} cannot be read: {}", config_path(d), e.what()));
        }
        if (wrong.empty()) {
            out.ok(path, fmt::format("{}, content hash {}, trace and config match", formats::dataset_layout,
                                     short_hash(found)));
        } else {
            std::string all;
            for (const auto& w : wrong) all += (all.empty() ? "" : "; ") + w;
            out.mismatch(path, all);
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
            std::error_code ec;
            if (fs::exists(jobs[i].log, ec)) {
                const auto lines = split_lines(read_file(jobs[i].log));
                for (std::size_t k = lines.size() > 3 ? lines.size() - 3 : 0; k < lines.size(); ++k) {
                    tail += (tail.empty() ? "" : " / ") + lines[k];
                }
            }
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
                                     short_hash(found), short_hash(d.content_hash), d.davn_version, d.davn_commit,
                                     d.model_version, version(), git_commit(), made.string()));
        }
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
        jobs.push_back(davn_job(o.davn_binary,
                                {"traffic", "--density", fmt::format("{:g}", p.density_veh_per_km), "--seed",
                                 std::to_string(p.seed), "--duration", seconds_text(p.duration_ms), "--warmup",
                                 seconds_text(p.warmup_ms), "--aggressive", fmt::format("{:g}", p.aggressive_share),
                                 "--emergency", fmt::format("{:g}", p.emergency_share), "--scenario",
                                 (bag / run_path(*run) / "scenario").string(), "-o", run_dir.string()},
                                work.path / ("traffic-" + run->name + ".log"), run_path(*run)));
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
        if (it == ingest_of.end() || state[it->second] != JobState::ok) {
            work.keep = true;
            continue;
        }
        const auto j = describe_file(work.path / "traces" / (t.name + ".h5"));
        const auto found = j.value("content_hash", std::string());
        if (found == t.content_hash) {
            out.ok(trace_path(t), fmt::format("regenerated from scratch (SUMO, ingest): the same content hash {}",
                                              short_hash(found)));
        } else {
            work.keep = true;
            out.mismatch(trace_path(t), fmt::format("regenerated from scratch with content hash {}, the release has {} "
                                                    "(kept under {})",
                                                    short_hash(found), short_hash(t.content_hash), work.path.string()));
        }
    }
    for (std::size_t n = 0; n < rec.datasets.size(); ++n) {
        if (replay_job[n] == static_cast<std::size_t>(-1) || state[replay_job[n]] != JobState::ok) continue;
        const auto& d = rec.datasets[n];
        const auto j = describe_file(work.path / "datasets" / (d.name + ".h5"));
        const auto found = j.value("content_hash", std::string());
        if (found == d.content_hash) {
            out.ok(dataset_path(d), fmt::format("regenerated from scratch: the same content hash {}", short_hash(found)));
        } else {
            work.keep = true;
            out.mismatch(dataset_path(d), fmt::format("regenerated from scratch with content hash {}, the release has "
                                                      "{} (kept under {})",
                                                      short_hash(found), short_hash(d.content_hash),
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
    const auto rec = release_from_json(read_file(record_path), "data/release.json");
    check_contents(o.bag, rec, out);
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
