// SPDX-License-Identifier: MIT
// Sweep plans (jobs.json), the index rebuilt from what is present, shared
// stores, and what killed jobs leave: real SUMO runs of 20 simulated seconds.
#include "common/files.hpp"
#include "common/process.hpp"
#include "common/random.hpp"
#include "common/sha256.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <csignal>
#include <map>
#include <thread>

namespace fs = std::filesystem;
using davn::test::run_davn;
using davn::test::TempDir;
using json = nlohmann::json;

namespace {

json read_json(const fs::path& p) { return json::parse(davn::test::read_file(p)); }

// Every file below `dir` (temporaries aside) with its sha256, by relative path.
std::map<std::string, std::string> digests(const fs::path& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = davn::sha256_file(e.path());
    }
    return out;
}

const char* grid = R"("channel.interference" = ["all", "none"])";

} // namespace

TEST_CASE("sweep --plan writes what an engine needs and runs nothing", "[pipeline][sweep][plan]") {
    TempDir dir;
    davn::test::write_file(dir / "s.toml", davn::test::short_sweep_text(grid));
    const auto out = dir / "out";
    auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "--plan"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out == (out / "jobs.json").string() + "\n");

    const auto plan = read_json(out / "jobs.json");
    CHECK(plan["format"] == "davn-jobs/1");
    CHECK(plan["sweep"] == "t");
    CHECK(plan["store"] == ".");
    CHECK(plan["davn"] == fs::canonical(davn::test::davn_binary()).string());
    const auto& jobs = plan["jobs"];
    REQUIRE(jobs.size() == 4);
    const std::vector<std::string> kinds{"traffic", "ingest", "replay", "replay"};
    for (std::size_t i = 0; i < 4; ++i) {
        const auto& j = jobs[i];
        CHECK(j["kind"] == kinds[i]);
        CHECK(j["command"][0] == "davn");
        CHECK(j["command"][1] == kinds[i]);
        CHECK(j["group"] == jobs[0]["group"]);  // one (density, seed) chain
        CHECK(j["log"] == fmt::format("logs/{}-{}.log", kinds[i], j["key"].get<std::string>().substr(0, 16)));
        CHECK(j["outputs"].size() == 1);
        for (const auto& in : j["inputs"]) {
            // Each input is another job's output or a config the plan wrote.
            const bool planned = fs::exists(out / in.get<std::string>());
            bool made = false;
            for (const auto& other : jobs) made = made || other["outputs"][0] == in;
            CHECK((planned || made));
        }
    }
    CHECK(jobs[1]["depends"] == json::array({jobs[0]["key"]}));
    CHECK(jobs[2]["depends"] == json::array({jobs[1]["key"]}));
    CHECK(jobs[0]["parameters"]["density"] == 10);
    CHECK(jobs[2]["parameters"]["channel.interference"] == "all");
    // The traffic job carries the SUMO and scenario it was planned for.
    const auto traffic = jobs[0]["command"].get<std::vector<std::string>>();
    CHECK(std::find(traffic.begin(), traffic.end(), "--expect-sumo") != traffic.end());
    CHECK(std::find(traffic.begin(), traffic.end(), "--expect-scenario") != traffic.end());
    // Every replay's config is written, and it is the config its key was made of.
    for (std::size_t i = 2; i < 4; ++i) {
        const auto config = out / jobs[i]["inputs"][1].get<std::string>();
        REQUIRE(fs::exists(config));
        CHECK_THAT(davn::test::read_file(config), Catch::Contains(i == 2 ? "interference = \"all\"" : "interference = \"none\""));
    }
    CHECK(fs::is_empty(out / "runs"));
    CHECK(fs::is_empty(out / "datasets"));
    CHECK_FALSE(fs::exists(out / "index.json"));

    r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "--list"});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("to run   traffic " + jobs[0]["outputs"][0].get<std::string>()));
    CHECK_THAT(r.out, Catch::EndsWith("4 jobs: 0 done, 0 running, 0 failed, 4 to run\n"));

    SECTION("the plan's own commands, run in its folder, make what davn sweep makes") {
        // As an engine runs them: in plan order, in the output folder.
        for (const auto& j : jobs) {
            auto args = j["command"].get<std::vector<std::string>>();
            args.erase(args.begin());
            davn::Command c;
            c.program = davn::test::davn_binary();
            c.args = args;
            c.cwd = out;
            const auto ran = davn::capture(c);
            INFO(ran.output);
            REQUIRE(ran.status.ok());
        }
        r = run_davn({"sweep", (out / "jobs.json").string(), "--status"});
        REQUIRE(r.status == 0);
        CHECK(r.out == "sweep t: 4 jobs: 4 done, 0 running, 0 failed, 0 to run\n");
        r = run_davn({"sweep", (out / "jobs.json").string(), "--index"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        CHECK_THAT(r.out, Catch::Contains("(2 datasets)"));
        const auto index = read_json(out / "index.json");
        CHECK(index["complete"] == true);

        // The same sweep run by davn sweep in another folder: the same bytes,
        // fresh SUMO run included.
        const auto other = dir / "other";
        r = run_davn({"sweep", (dir / "s.toml").string(), "-o", other.string(), "-j", "2", "-q"});
        REQUIRE(r.status == 0);
        auto made = digests(out), again = digests(other);
        for (auto* d : {&made, &again}) {
            std::erase_if(*d, [](const auto& kv) { return kv.first.starts_with("logs/"); });
        }
        CHECK(made == again);
        CHECK(made.size() == 2 + 2 + 2 + 1 + 13 + 2);  // sweep/, configs, datasets, trace, run, jobs and index
    }
    SECTION("--index names what is missing and failed, and exits 1") {
        davn::test::write_file(out / jobs[0]["log"].get<std::string>(), "sumo: killed\n");
        r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "--index"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("traffic density 10 seed 3 failed; log") &&
                              Catch::Contains("replay density 10 seed 3 channel.interference=\"all\" to run") &&
                              Catch::Contains("4 of 4 jobs are not done"));
        CHECK_THAT(r.out, Catch::Contains("1 failed, 3 to run"));
        const auto index = read_json(out / "index.json");
        CHECK(index["complete"] == false);
        CHECK(index["datasets"].empty());
    }
    SECTION("a jobs.json cannot be planned again or run") {
        r = run_davn({"sweep", (out / "jobs.json").string()});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("is a plan: give the sweep file"));
    }
}

TEST_CASE("sweeps share a store, keep their own index, and resolve paths against the sweep file",
          "[pipeline][sweep][store]") {
    TempDir dir;
    const auto text = davn::test::short_sweep_text(grid);
    // Two sweeps over the same traffic, one store; output and store are the files' own.
    fs::create_directories(dir / "sweeps");
    davn::test::write_file(dir / "sweeps/a.toml", "output = \"../a\"\nstore = \"../store\"\n" + text);
    auto b = text;
    b.replace(b.find("name = \"t\""), 10, "name = \"u\"");
    b.replace(b.find(R"(["all", "none"])"), 15, R"(["all"])");
    davn::test::write_file(dir / "sweeps/b.toml", "output = \"../b\"\nstore = \"../store\"\n" + b);

    auto r = run_davn({"sweep", (dir / "sweeps/a.toml").string(), "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("4 jobs, 4 to run, 0 up to date"));
    REQUIRE(fs::exists(dir / "a/index.json"));
    CHECK_FALSE(fs::exists(dir / "a/runs"));
    const auto index_a = davn::test::read_file(dir / "a/index.json");
    const auto a = json::parse(index_a);
    CHECK(a["store"] == "../store");
    CHECK(a["datasets"][0]["run"].get<std::string>().starts_with("../store/runs/"));

    r = run_davn({"sweep", (dir / "sweeps/b.toml").string(), "-q"});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("3 jobs, 0 to run, 3 up to date"));  // its one replay is a's first
    CHECK(davn::test::read_file(dir / "a/index.json") == index_a);
    CHECK(read_json(dir / "b/index.json")["datasets"].size() == 1);

    // A release takes a sweep whose store lies beside it.
    r = run_davn({"release", (dir / "a/index.json").string(), "-o", (dir / "rel").string(), "--name", "x",
                  "--version", "1.0.0", "--date", "2026-01-01"});
    INFO(r.err);
    CHECK(r.status == 0);

    // Another sweep aimed at a's folder is refused: it would replace a's index.
    r = run_davn({"sweep", (dir / "sweeps/b.toml").string(), "-o", (dir / "a").string()});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("it holds sweep 't'") && Catch::Contains("store ="));
    CHECK(davn::test::read_file(dir / "a/index.json") == index_a);
}

TEST_CASE("a chain's traffic job makes its trace as SUMO runs, and the ingest job keeps it", "[pipeline][sweep][trace]") {
    davn::test::TempDir tmp("davn-sweep-trace");
    const auto dir = tmp.path();
    davn::test::write_file(dir / "s.toml", davn::test::short_sweep_text("\"seed\" = [1]\n"));
    const auto out = dir / "out";
    auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto plan = read_json(out / "jobs.json");
    std::string run, trace, ingest_log;
    for (const auto& j : plan["jobs"]) {
        if (j["kind"] == "traffic") run = j["outputs"][0];
        if (j["kind"] == "ingest") {
            trace = j["outputs"][0];
            ingest_log = j["log"];
            CHECK(j["command"].back() == "--if-missing");
        }
    }
    REQUIRE_FALSE(trace.empty());
    CHECK_THAT(davn::test::read_file(out / ingest_log), Catch::Contains("davn ingest: keeping '" + trace + "'"));
    // The trace is the one davn ingest makes of the run.
    REQUIRE(run_davn({"ingest", (out / run).string(), "-o", (dir / "again.h5").string()}).status == 0);
    CHECK(davn::test::read_file(out / trace) == davn::test::read_file(dir / "again.h5"));

    SECTION("keeping an existing output contradicts --force") {
        r = run_davn({"ingest", (out / run).string(), "-o", (out / trace).string(), "--if-missing", "--force"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("--if-missing and --force contradict each other"));
        r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "1", "-o", (dir / "run").string(),
                      "--trace-if-missing", (out / trace).string(), "--force"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("--trace-if-missing and --force contradict each other"));
        CHECK_FALSE(fs::exists(dir / "run"));
    }
    SECTION("a stored run without its trace is ingested by the ingest job") {
        fs::remove(out / trace);
        r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "-q"});
        REQUIRE(r.status == 0);
        CHECK_THAT(davn::test::read_file(out / ingest_log), !Catch::Contains("keeping"));
        CHECK(davn::test::read_file(out / trace) == davn::test::read_file(dir / "again.h5"));
    }
}

TEST_CASE("temporaries of killed jobs are removed, live ones are kept", "[pipeline][sweep][killed]") {
    TempDir dir;
    davn::test::write_file(dir / "s.toml", davn::test::short_sweep_text(grid));
    const auto out = dir / "out";
    REQUIRE(run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "--plan"}).status == 0);
    const auto plan = read_json(out / "jobs.json");
    const auto run = fs::path(plan["jobs"][0]["outputs"][0].get<std::string>());
    const auto host = davn::host_name();

    // A writer that is gone on this host (no one holds its output's lock);
    // a davn that runs (this test's own davn child, which holds it);
    // another host's, old and recent.
    const auto gone = out / "runs" / fmt::format(".{}.tmp-{}-{}-0000abcd", run.filename().string(), host, 999999999);
    const auto trace = fs::path(plan["jobs"][1]["outputs"][0].get<std::string>());
    const auto old = out / "traces" / fmt::format(".{}.tmp-elsewhere-12-0000abcd", trace.filename().string());
    const auto recent = out / "datasets" / ".x.h5.tmp-elsewhere-13-0000abcd";
    fs::create_directories(gone);
    davn::test::write_file(gone / "fcd.xml.gz", "partial");
    davn::test::write_file(old, "partial");
    fs::last_write_time(old, fs::file_time_type::clock::now() - std::chrono::hours(7));
    davn::test::write_file(recent, "partial");

    const auto r = run_davn({"sweep", (out / "jobs.json").string(), "--status"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains(fmt::format("removed the stale temporary {} (its writer, process 999999999 on "
                                                  "{}, holds no lock on it: it is gone)",
                                                  gone.string(), host)));
    CHECK_THAT(r.err, Catch::Contains("untouched for 7 h, written on host elsewhere"));
    CHECK_FALSE(fs::exists(gone));
    CHECK_FALSE(fs::exists(old));
    CHECK(fs::exists(recent));  // another host's writer may still be at work
    CHECK(r.out == "sweep t: 4 jobs: 0 done, 0 running, 0 failed, 4 to run\n");

    // A temporary of this host's live davn counts its job as running.
    davn::Command c;
    c.program = davn::test::davn_binary();
    c.args = {"traffic", "--density", "10", "--seed", "3", "--duration", "3600", "-o", (out / run).string()};
    c.stdout_file = c.stderr_file = dir / "traffic.log";
    auto child = davn::Process::start(c);
    bool seen = false;
    for (int i = 0; i < 200 && !seen; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        for (const auto& t : davn::temporaries_in(out / "runs", std::chrono::hours(6))) seen = seen || t.alive;
    }
    CHECK(seen);
    const auto live = run_davn({"sweep", (out / "jobs.json").string(), "--status"});
    CHECK(live.out == "sweep t: 4 jobs: 0 done, 1 running, 0 failed, 3 to run\n");
    ::kill(child.pid(), SIGKILL);  // as a cluster kills a job; its SUMO goes with it
    child.wait();
    const auto after = run_davn({"sweep", (out / "jobs.json").string(), "--status"});
    CHECK_THAT(after.err, Catch::Contains("removed the stale temporary"));
    CHECK(after.out == "sweep t: 4 jobs: 0 done, 0 running, 0 failed, 4 to run\n");
    for (const auto& e : fs::directory_iterator(out / "runs")) {
        CHECK_THAT(e.path().filename().string(), !Catch::Contains(".tmp-"));
    }
}

TEST_CASE("a sweep killed in every stage and resumed gives the datasets of one run through",
          "[pipeline][sweep][killed]") {
    TempDir dir;
    // Two chains of 300 s, so that each stage lasts long enough to be hit.
    auto text = davn::test::short_sweep_text(grid);
    text.replace(text.find("densities = [10]"), 16, "densities = [10, 20]");
    text.replace(text.find("duration = 20"), 13, "duration = 300");
    davn::test::write_file(dir / "s.toml", text);
    auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", (dir / "whole").string(), "-j", "2", "-q"});
    REQUIRE(r.status == 0);
    const auto whole = digests(dir / "whole");

    const auto out = dir / "killed";
    const auto has_temporary = [&](const char* folder) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(out / folder, ec)) {
            if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
        }
        return false;
    };
    // Processes (SUMO among them) still working in the test's folder.
    const auto left_running = [&] {
        std::size_t n = 0;
        std::error_code ec;
        for (const auto& p : fs::directory_iterator("/proc", ec)) {
            std::error_code e;
            const auto cwd = fs::read_symlink(p.path() / "cwd", e);
            if (!e && cwd.string().starts_with(dir.path().string())) ++n;
        }
        return n;
    };
    davn::SplitMix64 rng(20261216);
    std::map<std::string, int> hits;
    for (int round = 0; round < 6; ++round) {
        const char* stage = std::array{"runs", "traces", "datasets"}[round % 3];
        davn::Command c;
        c.program = davn::test::davn_binary();
        c.args = {"sweep", (dir / "s.toml").string(), "-o", out.string(), "-j", "2", "-q"};
        c.stdout_file = c.stderr_file = dir / fmt::format("round-{}.log", round);
        c.own_process_group = true;
        auto sweep = davn::Process::start(c);
        // Until a job of this stage writes, then a little later, at random.
        bool seen = false;
        for (int i = 0; i < 20000 && !seen && ::kill(sweep.pid(), 0) == 0; ++i) {
            seen = has_temporary(stage);
            if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(500));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(rng.next() % 50));
        // The whole group at once, as a scheduler kills a job.
        ::kill(-sweep.pid(), SIGKILL);
        const auto status = sweep.wait();
        if (seen && status.text().find("SIGKILL") != std::string::npos) ++hits[stage];
        // davn's children, SUMO included, go with it.
        for (int i = 0; i < 100 && left_running() > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        CHECK(left_running() == 0);
    }
    INFO("runs " << hits["runs"] << ", traces " << hits["traces"] << ", datasets " << hits["datasets"]);
    CHECK(hits["runs"] > 0);
    CHECK(hits["traces"] > 0);
    CHECK(hits["datasets"] > 0);
    r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "-j", "2", "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    auto resumed = digests(out);
    auto expected = whole;
    for (auto* d : {&resumed, &expected}) {
        std::erase_if(*d, [](const auto& kv) { return kv.first.starts_with("logs/"); });
    }
    CHECK(resumed == expected);
    for (const auto& sub : {"runs", "traces", "datasets", "configs"}) {
        for (const auto& e : fs::directory_iterator(out / sub)) {
            CHECK_THAT(e.path().filename().string(), !Catch::Contains(".tmp-") && !Catch::EndsWith(".lock"));
        }
    }
}

TEST_CASE("an empty run folder is not a done run, and no sweep takes another's folder",
          "[pipeline][sweep][store]") {
    TempDir dir;
    davn::test::write_file(dir / "s.toml", davn::test::short_sweep_text(grid));
    const auto out = dir / "out";
    REQUIRE(run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "--plan"}).status == 0);
    const auto run = read_json(out / "jobs.json")["jobs"][0]["outputs"][0].get<std::string>();
    fs::create_directories(out / run);  // as Snakemake leaves it when the job failed
    auto r = run_davn({"sweep", (out / "jobs.json").string(), "--status"});
    CHECK(r.out == "sweep t: 4 jobs: 0 done, 0 running, 0 failed, 4 to run\n");
    r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "-q"});
    INFO(r.err);
    CHECK(r.status == 0);  // the traffic job ran into the empty folder
    CHECK(fs::exists(out / run / "manifest.json"));

    // --index, --status and --list of another sweep in this folder are refused.
    auto other = davn::test::short_sweep_text(grid);
    other.replace(other.find("name = \"t\""), 10, "name = \"u\"");
    davn::test::write_file(dir / "u.toml", other);
    const auto index = davn::test::read_file(out / "index.json");
    for (const char* mode : {"--index", "--status", "--list"}) {
        r = run_davn({"sweep", (dir / "u.toml").string(), "-o", out.string(), mode});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("it holds sweep 't'"));
    }
    CHECK(davn::test::read_file(out / "index.json") == index);

    // A folder an older davn made (a jobs.json without format or name) is
    // known by its index, and its plan is replaced.
    davn::test::write_file(out / "jobs.json", R"({"jobs": [{"index": 0, "kind": "traffic"}]})");
    r = run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "--plan"});
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK(read_json(out / "jobs.json")["format"] == "davn-jobs/1");

    // A sweep's name goes into folders and scripts: plain characters only.
    davn::test::write_file(dir / "bad.toml", "name = \"a b\"\n" + davn::test::short_sweep_text(grid).substr(11));
    r = run_davn({"sweep", (dir / "bad.toml").string(), "--plan"});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("invalid sweep name 'a b' at " + (dir / "bad.toml").string() + ":1:8"));
}

TEST_CASE("a damaged or foreign jobs.json is refused, naming the file and the job", "[pipeline][sweep][plan][errors]") {
    TempDir dir;
    davn::test::write_file(dir / "s.toml", davn::test::short_sweep_text(grid));
    const auto out = dir / "out";
    REQUIRE(run_davn({"sweep", (dir / "s.toml").string(), "-o", out.string(), "--plan"}).status == 0);
    const auto jobs = out / "jobs.json";
    const auto good = davn::test::read_file(jobs);
    auto status_of = [&](const std::string& text) {
        davn::test::write_file(jobs, text);
        return run_davn({"sweep", jobs.string(), "--status"});
    };
    auto text = good;
    text.replace(text.find("davn-jobs/1"), 11, "davn-jobs/9");
    auto r = status_of(text);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains(jobs.string() + ": format is 'davn-jobs/9', expected 'davn-jobs/1'"));

    // The second job's dependency no longer names the first.
    const auto plan = json::parse(good);
    const auto first = plan["jobs"][0]["key"].get<std::string>();
    text = good;
    text.replace(text.find("\"depends\":[\"" + first), 12 + 4, "\"depends\":[\"0000");
    r = status_of(text);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains(jobs.string() + ": job 1: it depends on '0000"));

    r = status_of(good.substr(0, good.size() / 2));
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("cannot read " + jobs.string() + ": job "));
}
