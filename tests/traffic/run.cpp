// SPDX-License-Identifier: MIT
// `davn traffic` end to end: real SUMO runs, SUMOs that fail in the ways
// real runs fail (fake programs via DAVN_SUMO / DAVN_NETCONVERT), and usage
// errors.
#include "common/sha256.hpp"
#include "ingest/fcd_check.hpp"
#include "ingest/fcd_reader.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cstdlib>
#include <sys/stat.h>
#include <sys/wait.h>

using davn::test::read_file;
using davn::test::run_davn;
using davn::test::TempDir;
using davn::test::write_file;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

json manifest_of(const fs::path& dir) { return json::parse(read_file(dir / "manifest.json")); }

fs::path script(const TempDir& tmp, const std::string& name, const std::string& body) {
    const auto p = tmp / name;
    write_file(p, "#!/bin/sh\n" + body);
    ::chmod(p.c_str(), 0755);
    return p;
}

// A fake sumo answers --version like the real one, then does `body`.
fs::path fake_sumo(const TempDir& tmp, const std::string& name, const std::string& body) {
    return script(tmp, name,
                  "if [ \"$1\" = --version ]; then echo 'Eclipse SUMO sumo Version 1.15.0'; "
                  "exit 0; fi\n" +
                      body);
}

void check_failed_run(const davn::test::RunResult& r, const fs::path& run,
                      const std::string& failure) {
    CHECK(r.status == 1);
    CHECK_FALSE(fs::exists(run));
    fs::path failed = run;
    failed += ".failed";
    REQUIRE(fs::exists(failed / "manifest.json"));
    const auto m = manifest_of(failed);
    CHECK(m["status"] == "failed");
    CHECK_THAT(m["failure"].get<std::string>(), Catch::Contains(failure));
    CHECK_THAT(r.err, Catch::Contains("the run failed: ") && Catch::Contains(failure));
    CHECK_THAT(r.err, Catch::Contains(".failed"));
    // No temporary sibling is left behind.
    for (const auto& e : fs::directory_iterator(run.parent_path())) {
        CHECK_THAT(e.path().filename().string(), !Catch::Contains(".tmp-"));
    }
}

} // namespace

TEST_CASE("a short real run records a complete, checked run folder", "[traffic][sumo]") {
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    // 60 simulated seconds at 10 veh/km: 40 vehicles, 150 steps, under a second.
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "3", "--duration", "60",
                             "-o", run.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    for (const char* f : {"fcd.xml.gz", "collisions.xml", "manifest.json", "run.sumocfg",
                          "network.net.xml", "routes.rou.xml", "sumo.log", "netconvert.log",
                          "scenario/ring.nod.xml", "scenario/ring.edg.xml",
                          "scenario/vtypes.add.xml"}) {
        CHECK(fs::exists(run / f));
    }
    const auto m = manifest_of(run);
    CHECK(m["status"] == "ok");
    CHECK(m["format"] == "davn-traffic-run/4");
    // davn compressed the FCD (SUMO wrote plain XML into a FIFO, now gone).
    CHECK(m["fcd_compression"]["library"] == "libdeflate 1.14");
    CHECK(m["fcd_compression"]["level"] == 3);
    CHECK_FALSE(fs::exists(fs::symlink_status(run / "fcd.xml")));
    CHECK(m["clock"] == "1970-01-01 00:00:00 UTC (libfaketime)");
    CHECK_THAT(m["sumo"]["version"].get<std::string>(), Catch::Contains("SUMO"));
    CHECK(m["sumo"]["exit_status"] == 0);
    CHECK(m["parameters"]["seed"] == 3);
    CHECK(m["parameters"]["duration_ms"] == 60000);
    CHECK(m["parameters"]["warmup_ms"] == 0);
    CHECK(m["parameters"]["step_ms"] == 400);
    CHECK_THAT(m["parameters"]["density_veh_per_km"].get<double>(), Catch::WithinAbs(10, 0));
    // round(10 * 4.002) = 40; round(0.15 * 40) = 6; round(0.03 * 40) = 1.
    CHECK(m["vehicles"]["total"] == 40);
    CHECK(m["vehicles"]["aggressive"] == 6);
    CHECK(m["vehicles"]["emergency"] == 1);
    CHECK(m["vehicles"]["ordinary"] == 33);
    CHECK(m["command_line"].size() == 10);
    CHECK(m["command_line"][1] == "traffic");
    CHECK(m["davn"]["version"].is_string());
    CHECK(m["davn"]["commit"].is_string());
    CHECK(m["scenario"]["sha256"].get<std::string>().size() == 64);
    CHECK(m["job"].get<std::string>().size() == 64);
    CHECK_FALSE(m.contains("wall_time_s"));  // a measurement, not a record of what made the run

    // SUMO writes exactly the vehicle attributes a trace keeps: none ignored, none missing.
    struct Nothing : davn::ingest::FcdHandler {
        void on_batch(davn::ingest::FcdBatch&) override {}
    } nothing;
    davn::ingest::FcdReader reader(run / "fcd.xml.gz");
    reader.read(nothing);
    CHECK(reader.summary().ignored_attributes.empty());
    CHECK(reader.summary().present == (davn::ingest::attr_angle | davn::ingest::attr_type | davn::ingest::attr_pos |
                                       davn::ingest::attr_lane | davn::ingest::attr_acceleration |
                                       davn::ingest::attr_leader));

    // Every file is listed with its sha256, and nothing else.
    std::size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(run)) {
        if (e.is_regular_file() && e.path().filename() != "manifest.json") {
            ++files;
            const auto rel = fs::relative(e.path(), run).generic_string();
            INFO(rel);
            REQUIRE(m["files"].contains(rel));
            CHECK(m["files"][rel] == davn::sha256_file(e.path()));
        }
    }
    CHECK(m["files"].size() == files);

    // The FCD, checked independently of davn's own check.
    const auto s = davn::ingest::scan_fcd(run / "fcd.xml.gz");
    CHECK(s.closed);
    REQUIRE(s.times_ms.size() == 150);
    for (std::size_t i = 0; i < s.times_ms.size(); ++i) {
        CHECK(s.times_ms[i] == static_cast<std::int64_t>(i) * 400);
        CHECK(s.vehicles[i] == 40);
    }
    // Front bumpers on the lane centres, 637 +- 3.2 m (and never beyond the
    // carriageway's edges at 637 +- 4.8 m).
    CHECK(s.radius_min_m > 637.0 - 4.8);
    CHECK(s.radius_max_m < 637.0 + 4.8);
    CHECK_THAT(s.radius_min_m, Catch::WithinAbs(633.8, 0.2));
    CHECK_THAT(s.radius_max_m, Catch::WithinAbs(640.2, 0.2));
    CHECK(m["recording"]["timesteps"] == 150);
    CHECK(m["recording"]["last_time_ms"] == 59600);

    // The configuration asks for what the run must contain.
    const auto cfg = read_file(run / "run.sumocfg");
    CHECK_THAT(cfg, Catch::Contains(R"(<step-length value="0.4"/>)"));
    CHECK_THAT(cfg, Catch::Contains(R"(<seed value="3"/>)"));
    CHECK_THAT(cfg, Catch::Contains(R"(<time-to-teleport value="-1"/>)"));
    CHECK_THAT(cfg, Catch::Contains(R"(<collision.mingap-factor value="0"/>)"));
    CHECK_THAT(cfg, Catch::Contains(R"(<fcd-output.max-leader-distance value="100"/>)"));
    CHECK_THAT(cfg, Catch::Contains(R"(<fcd-output value="fcd.xml"/>)"));
    CHECK_THAT(read_file(run / "collisions.xml"), Catch::Contains("</collisions>"));
    // A standard gzip file, as gzip itself reads it, holding SUMO's plain
    // FCD as written: what SUMO writes when the configuration is run again.
    CHECK(std::system(("gzip -t '" + (run / "fcd.xml.gz").string() + "'").c_str()) == 0);
    // SUMO run again on the folder's configuration writes that XML (its
    // "generated on" date aside, as this run is not under the frozen clock).
    CHECK(std::system(("cd '" + tmp.path().string() + "' && rm -rf rerun && cp -r run rerun && cd rerun && "
                       "SUMO_HOME=/usr/share/sumo sumo -c run.sumocfg >/dev/null 2>&1 && "
                       "gzip -dc ../run/fcd.xml.gz | grep -v 'generated on' > want.xml && "
                       "grep -v 'generated on' fcd.xml | cmp -s - want.xml")
                          .c_str()) == 0);

    SECTION("the same seed gives the same routes") {
        const auto again = tmp / "again";
        REQUIRE(run_davn({"traffic", "--density", "10", "--seed", "3", "--duration", "60", "-o",
                          again.string()})
                    .status == 0);
        CHECK(read_file(again / "routes.rou.xml") == read_file(run / "routes.rou.xml"));
        CHECK(manifest_of(again)["job"] == m["job"]);
    }
    SECTION("an existing run folder is refused without --force") {
        const auto again = run_davn({"traffic", "--density", "10", "--seed", "3", "--duration",
                                     "60", "-o", run.string()});
        CHECK(again.status == 1);
        CHECK_THAT(again.err, Catch::Contains("exists; use --force"));
        const auto forced = run_davn({"traffic", "--density", "10", "--seed", "4", "--duration",
                                      "4", "--force", "-o", run.string()});
        CHECK(forced.status == 0);
        CHECK(manifest_of(run)["parameters"]["seed"] == 4);
    }
}

TEST_CASE("davn traffic makes the folders its output goes in", "[traffic][sumo]") {
    TempDir tmp("davn-traffic");
    const auto run = tmp / "out/runs/r1";
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "3", "--duration", "4", "-o", run.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(manifest_of(run)["status"] == "ok");
}

TEST_CASE("the same job run twice gives the same bytes in every file", "[traffic][sumo][determinism]") {
    TempDir tmp("davn-traffic");
    // The same relative -o from two folders: the command line is part of the manifest.
    for (const char* d : {"a", "b"}) {
        fs::create_directories(tmp / d);
        const auto r = davn::test::run("/bin/sh", {"-c", std::string("cd '") + (tmp / d).string() + "' && '" +
                                                             davn::test::davn_binary().string() + "' traffic --density 10 --seed 3 "
                                                                           "--duration 8 -o run"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        // SUMO dates its outputs to the second: without the frozen clock the
        // second run would differ in every "generated on" line.
        std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    }
    std::size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(tmp / "a/run")) {
        if (!e.is_regular_file()) continue;
        const auto rel = fs::relative(e.path(), tmp / "a/run");
        INFO(rel.string());
        CHECK(davn::sha256_file(e.path()) == davn::sha256_file(tmp / "b/run" / rel));
        ++files;
    }
    // fcd, collisions, manifest, run.sumocfg, network, routes, two logs, and
    // the ring's five files under scenario/.
    CHECK(files == 13);
    CHECK_THAT(davn::test::read_file(tmp / "a/run/collisions.xml"), Catch::Contains("generated on 1970-01-01 00:00:00"));
}

TEST_CASE("davn traffic --trace makes the trace davn ingest makes, byte for byte", "[traffic][sumo][trace]") {
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    const auto trace = tmp / "live.h5";
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "3", "--duration", "20", "-o", run.string(),
                             "--trace", trace.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("davn traffic: trace of 50 steps, 2000 records, 40 vehicles ready"));
    CHECK_THAT(r.err, !Catch::Contains("read again"));
    REQUIRE(run_davn({"ingest", run.string(), "-o", (tmp / "after.h5").string()}).status == 0);
    CHECK(read_file(trace) == read_file(tmp / "after.h5"));
    // With the road of the network netconvert made for the run (D31).
    CHECK_THAT(run_davn({"inspect", trace.string()}).out,
               Catch::Contains("road: 6 lanes on 2 edges") && Catch::Contains("(source network: its convBoundary)"));
    CHECK_THAT(r.err, !Catch::Contains("no network"));
    // The run is the one made without --trace.
    const auto plain = tmp / "plain";
    REQUIRE(run_davn({"traffic", "--density", "10", "--seed", "3", "--duration", "20", "-o", plain.string()}).status ==
            0);
    CHECK(manifest_of(plain)["files"] == manifest_of(run)["files"]);

    SECTION("an existing trace is refused before SUMO runs") {
        const auto again = run_davn({"traffic", "--density", "10", "--seed", "3", "--duration", "20", "-o",
                                     (tmp / "other").string(), "--trace", trace.string()});
        CHECK(again.status == 1);
        CHECK_THAT(again.err, Catch::Contains(trace.string()));
        CHECK_FALSE(fs::exists(tmp / "other"));
    }
    SECTION("a trace inside the run folder is refused: the run's commit would take it") {
        const auto again = run_davn({"traffic", "--density", "10", "--seed", "3", "--duration", "20", "-o",
                                     run.string(), "--force", "--trace", (run / "t.h5").string()});
        CHECK(again.status == 2);
        CHECK_THAT(again.err, Catch::Contains("lies inside RUN_DIR"));
    }
    SECTION("a trace that is the run folder itself is refused") {
        const auto other = tmp / "other";
        const auto again = run_davn({"traffic", "--density", "10", "--seed", "3", "--duration", "20", "-o",
                                     other.string(), "--trace", other.string()});
        CHECK(again.status == 2);
        CHECK_THAT(again.err, Catch::Contains("lies inside RUN_DIR"));
        CHECK_FALSE(fs::exists(other));
    }
}

TEST_CASE("davn traffic --trace on a failed run or bad FCD leaves no trace", "[traffic][failure][trace]") {
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    const auto trace = tmp / "t.h5";
    SECTION("a failed run") {
        const auto sumo = fake_sumo(tmp, "sumo-fail", "printf '<fcd-export>\\n<timestep time=\"0.00\">' > fcd.xml\nexit 134\n");
        const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60", "-o", run.string(),
                                 "--trace", trace.string()},
                                {"DAVN_SUMO=" + sumo.string()});
        check_failed_run(r, run, "sumo exited with status 134");
        CHECK_FALSE(fs::exists(trace));
    }
    SECTION("an FCD that passes the run check but not the reader") {
        // One record without its speed: the run is complete, the trace
        // cannot be made; the stored file is read again for the exact place.
        const auto sumo = fake_sumo(tmp, "sumo-nospeed",
                                    "sumo \"$@\" --fcd-output real.xml || exit $?\n"
                                    "sed '0,/<vehicle id=\"v3\"/s/\\(<vehicle id=\"v3\".*\\) speed=\"[^\"]*\"/\\1/' "
                                    "real.xml > fcd.xml\nrm real.xml\n");
        const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "8", "-o", run.string(),
                                 "--trace", trace.string()},
                                {"DAVN_SUMO=" + sumo.string()});
        CHECK(r.status == 1);
        CHECK(fs::exists(run / "manifest.json"));
        CHECK_THAT(r.err, Catch::Contains("cannot find attribute 'speed' of vehicle 'v3' at fcd.xml.gz:"));
        CHECK_FALSE(fs::exists(trace));
        for (const auto& e : fs::directory_iterator(tmp.path()))
            CHECK_THAT(e.path().filename().string(), !Catch::Contains(".tmp-"));
    }
}

TEST_CASE("a planned traffic job refuses another SUMO or scenario, saying which", "[traffic][sumo][errors]") {
    TempDir tmp("davn-traffic");
    const std::vector<std::string> job{"traffic", "--density", "10", "--seed", "3", "--duration", "4"};
    auto with = [&](std::vector<std::string> extra) {
        auto args = job;
        args.insert(args.end(), extra.begin(), extra.end());
        return run_davn(args);
    };
    const auto sumo = with({"--expect-sumo", "Eclipse SUMO sumo Version 1.14.1", "-o", (tmp / "r1").string()});
    CHECK(sumo.status == 1);
    CHECK_THAT(sumo.err, Catch::Contains("planned for 'Eclipse SUMO sumo Version 1.14.1'") &&
                             Catch::Contains("Version 1.15"));
    CHECK_FALSE(fs::exists(tmp / "r1"));
    const auto scenario = with({"--expect-scenario", std::string(64, 'a'), "-o", (tmp / "r2").string()});
    CHECK(scenario.status == 1);
    CHECK_THAT(scenario.err, Catch::Contains("planned for the scenario with sha256 aaaa"));
    CHECK_FALSE(fs::exists(tmp / "r2"));
    // The planned values of this machine pass.
    const auto m = [&] {
        const auto r = with({"-o", (tmp / "r3").string()});
        REQUIRE(r.status == 0);
        return manifest_of(tmp / "r3");
    }();
    const auto ok = with({"--expect-sumo", m["sumo"]["version"].get<std::string>(), "--expect-scenario",
                          m["scenario"]["sha256"].get<std::string>(), "-o", (tmp / "r4").string()});
    CHECK(ok.status == 0);
}

TEST_CASE("a warm-up is simulated first and records from the warm-up time on",
          "[traffic][sumo]") {
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    const auto r = run_davn({"traffic", "--density", "5", "--seed", "1", "--warmup", "8",
                             "--duration", "4", "-o", run.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto s = davn::ingest::scan_fcd(run / "fcd.xml.gz");
    // 4 s / 0.4 s = 10 steps at simulation times 8.0 .. 11.6 s; round(5 * 4.002) = 20.
    REQUIRE(s.times_ms.size() == 10);
    CHECK(s.times_ms.front() == 8000);
    CHECK(s.times_ms.back() == 11600);
    CHECK(std::all_of(s.vehicles.begin(), s.vehicles.end(), [](auto v) { return v == 20; }));
    CHECK(manifest_of(run)["parameters"]["warmup_ms"] == 8000);
}

TEST_CASE("a SUMO that aborts mid-run gives a failed run", "[traffic][failure]") {
    TempDir tmp("davn-traffic");
    // What an assertion does: a gzip stream cut inside a record, the
    // collision file without its root's end, exit status 134.
    const auto sumo = fake_sumo(
        tmp, "sumo-abort",
        "printf '<fcd-export>\\n<timestep time=\"0.00\">\\n<vehicle id=\"v0\" x=\"637.0\" "
        "y=\"0.0\"/>\\n<vehicle id=\"v1\" x=' > fcd.xml\n"
        "printf '<collisions>\\n' > collisions.xml\n"
        "echo \"sumo: MSLCM_LC2013.cpp:1188: Assertion 'curr.lane != nullptr' failed.\" >&2\n"
        "exit 134\n");
    const auto run = tmp / "run";
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60",
                             "-o", run.string()},
                            {"DAVN_SUMO=" + sumo.string()});
    check_failed_run(r, run, "sumo exited with status 134");
    CHECK_THAT(r.err, Catch::Contains("Assertion 'curr.lane != nullptr' failed"));
    CHECK(manifest_of(fs::path(run.string() + ".failed"))["sumo"]["exit_status"] == 134);
}

TEST_CASE("a SUMO killed by a signal gives a failed run naming the signal", "[traffic][failure]") {
    TempDir tmp("davn-traffic");
    // The real SUMO, killed outright (an out-of-memory killer) after its first steps.
    const auto sumo = fake_sumo(tmp, "sumo-killed", "sumo \"$@\" & s=$!\nsleep 0.3\nkill -KILL $s $$\n");
    const auto run = tmp / "run";
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60", "-o", run.string()},
                            {"DAVN_SUMO=" + sumo.string()});
    check_failed_run(r, run, "sumo was killed by signal 9 (SIGKILL)");
    CHECK(manifest_of(fs::path(run.string() + ".failed"))["sumo"]["exit_status"] == 137);
}

TEST_CASE("a SUMO that exits 0 with its FCD cut short or missing gives a failed run", "[traffic][failure]") {
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    const auto xml = davn::test::gunzip(read_file(davn::test::source_dir() / "data/fixtures/ring-small/fcd.xml.gz"));
    write_file(tmp / "half.xml", xml.substr(0, xml.size() / 2));
    const std::string collisions = "printf '<collisions>\\n</collisions>\\n' > collisions.xml\n";
    SECTION("cut in the middle") {
        const auto sumo =
            fake_sumo(tmp, "sumo-cut", "cat '" + (tmp / "half.xml").string() + "' > fcd.xml\n" + collisions + "exit 0\n");
        const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60", "-o", run.string()},
                                {"DAVN_SUMO=" + sumo.string()});
        check_failed_run(r, run, "fcd.xml.gz is not closed (no </fcd-export>)");
        // What SUMO wrote is kept, compressed, for diagnosis.
        CHECK(davn::test::gunzip(read_file(fs::path(run.string() + ".failed") / "fcd.xml.gz")) ==
              xml.substr(0, xml.size() / 2));
    }
    SECTION("never written") {
        const auto sumo = fake_sumo(tmp, "sumo-none", collisions + "exit 0\n");
        const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60", "-o", run.string()},
                                {"DAVN_SUMO=" + sumo.string()});
        check_failed_run(r, run, "sumo wrote no FCD");
    }
}

TEST_CASE("a full disk while the FCD is stored gives a failed run naming the file", "[traffic][failure]") {
    // A file size limit stands in for a full disk: writes past it fail with
    // EFBIG. SUMO (the real one, 60 s) writes its small files under it; the
    // FCD, compressed, is above it.
    // davn ignores SIGXFSZ itself, so the limit as a shell or a scheduler
    // sets it (SIGXFSZ at its default) must give the same; and with --trace,
    // the trace being made must not crash HDF5 on the way out.
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    const auto trace = tmp / "trace.h5";
    const auto davn = davn::test::davn_binary();
    // Each section runs the check, so that each asserts something.
    const auto check_run = [&](const std::string& shell, const std::string& extra) {
        const auto cmd = shell + "ulimit -f 500; exec '" + davn.string() +
                         "' traffic --density 40 --seed 1 --duration 60 -o '" + run.string() + "'" + extra + " 2>'" +
                         (tmp / "err").string() + "'";
        const int status = std::system(("sh -c \"" + cmd + "\"").c_str());
        const auto err = read_file(tmp / "err");
        INFO(err);
        REQUIRE(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == 1);
        CHECK_THAT(err,
                   Catch::Contains("the run failed: cannot write '") && Catch::Contains("fcd.xml.gz': File too large"));
        CHECK_FALSE(fs::exists(run));
        CHECK(fs::exists(fs::path(run.string() + ".failed") / "manifest.json"));
        CHECK_FALSE(fs::exists(trace));
        // Nothing but the kept run and the log: no temporary run or trace.
        std::vector<std::string> left;
        for (const auto& e : fs::directory_iterator(tmp.path())) left.push_back(e.path().filename().string());
        std::sort(left.begin(), left.end());
        CHECK(left == std::vector<std::string>{"err", "run.failed"});
    };
    SECTION("SIGXFSZ ignored") { check_run("trap '' XFSZ; ", ""); }
    SECTION("SIGXFSZ at its default") { check_run("", ""); }
    SECTION("with --trace") { check_run("", " --trace '" + trace.string() + "'"); }
}

TEST_CASE("a SUMO stopped early exits 0 but gives a failed run", "[traffic][failure]") {
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    SECTION("stopped at 20 s of 60 (what SIGTERM leaves: closed files, exit 0)") {
        // The real SUMO, told to end early: its files are complete and closed.
        const auto sumo = fake_sumo(tmp, "sumo-short", "exec sumo \"$@\" --end 20\n");
        const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60",
                                 "-o", run.string()},
                                {"DAVN_SUMO=" + sumo.string()});
        check_failed_run(r, run, "fcd.xml.gz ends at time 19.6 s, not at the last step 59.6 s");
        const auto s = davn::ingest::scan_fcd(fs::path(run.string() + ".failed") /
                                                      "fcd.xml.gz");
        CHECK(s.closed);
    }
    SECTION("killed by SIGTERM") {
        // The real SUMO on a one-hour run, sent SIGTERM after half a second.
        const auto sumo = fake_sumo(tmp, "sumo-term",
                                    "sumo \"$@\" & pid=$!\nsleep 0.5\nkill -TERM $pid\n"
                                    "wait $pid\nexit $?\n");
        const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "-o",
                                 run.string()},
                                {"DAVN_SUMO=" + sumo.string()});
        check_failed_run(r, run, "");
        // SUMO exits 0 on SIGTERM with its files closed, so the short FCD
        // is what gives it away (unless the signal came before SUMO set up
        // its handler: then the status does).
        CHECK_THAT(r.err, Catch::Contains("fcd.xml.gz ends at time") ||
                              Catch::Contains("sumo exited with status 143"));
    }
}

TEST_CASE("a complete-looking FCD with a wrong record gives a failed run", "[traffic][failure]") {
    // The real SUMO runs 8 s; then one thing of what it wrote is spoilt.
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    // `edit` filters what SUMO wrote on its way into davn's FIFO.
    auto spoilt = [&](const std::string& name, const std::string& edit) {
        const auto sumo = fake_sumo(tmp, name, "sumo \"$@\" --fcd-output real.xml || exit $?\n" + edit +
                                                   " < real.xml > fcd.xml\nrm real.xml\nexit 0\n");
        return run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "8", "-o", run.string()},
                        {"DAVN_SUMO=" + sumo.string()});
    };
    SECTION("a vehicle missing from one timestep") {
        const auto r = spoilt("sumo-drop", "sed '/<timestep time=\"2.00\"/,/<\\/timestep>/{/id=\"v5\"/d}'");
        check_failed_run(r, run, "holds 39 vehicles, not 40");
    }
    SECTION("positions off the ring") {
        // Vehicle v0 put 2000 m east of the centre in every timestep.
        const auto r = spoilt("sumo-shift", "sed 's/\\(id=\"v0\" x=\"\\)[^\"]*/\\12000.00/'");
        check_failed_run(r, run, "outside the");
    }
    SECTION("a collision file left open") {
        const auto r = spoilt("sumo-open", "printf '<collisions>\\n' > collisions.xml; cat");
        check_failed_run(r, run, "collisions.xml is missing or not closed");
    }
}

TEST_CASE("davn stopped by SIGTERM passes it on and records a failed run",
          "[traffic][failure]") {
    TempDir tmp("davn-traffic");
    // The fake sumo plays the scheduler: it sends SIGTERM to davn (its
    // parent) and, like SUMO, exits 0 when davn passes the signal on.
    const auto sumo = fake_sumo(tmp, "sumo-sched",
                                "sleep 10 & s=$!\ntrap 'kill $s; exit 0' TERM\n"
                                "kill -TERM $PPID\nwait $s\nexit 3\n");
    const auto run = tmp / "run";
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60",
                             "-o", run.string()},
                            {"DAVN_SUMO=" + sumo.string()});
    check_failed_run(r, run, "stopped by signal 15 (SIGTERM) while sumo ran");
}

TEST_CASE("a SUMO that cannot load its net gives a failed run", "[traffic][failure]") {
    TempDir tmp("davn-traffic");
    // netconvert builds the net, then an edge is made to start at a junction
    // the net lacks: well-formed XML that SUMO refuses at load time.
    const auto netconvert = script(tmp, "netconvert-broken",
                                   "netconvert \"$@\" || exit $?\n"
                                   "sed -i 's/from=\"east\"/from=\"nowhere\"/' network.net.xml\n");
    const auto run = tmp / "run";
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60",
                             "-o", run.string()},
                            {"DAVN_NETCONVERT=" + netconvert.string()});
    check_failed_run(r, run, "sumo exited with status 1");
    CHECK_THAT(r.err, Catch::Contains("Error: Unknown from-node 'nowhere'"));
}

TEST_CASE("a net cut short is refused at the place it ends", "[traffic][failure]") {
    TempDir tmp("davn-traffic");
    const auto netconvert = script(tmp, "netconvert-cut",
                                   "netconvert \"$@\" || exit $?\n"
                                   "truncate -s -400 network.net.xml\n");
    const auto run = tmp / "run";
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "--duration", "60",
                             "-o", run.string()},
                            {"DAVN_NETCONVERT=" + netconvert.string()});
    check_failed_run(r, run, "cannot parse XML at network.net.xml:");
}

TEST_CASE("a missing sumo is named with how to install it", "[traffic][failure]") {
    TempDir tmp("davn-traffic");
    const auto run = tmp / "run";
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "1", "-o", run.string()},
                            {"DAVN_SUMO=" + (tmp / "no-such-sumo").string()});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("cannot find 'sumo'") &&
                          Catch::Contains("apt-get install sumo sumo-tools"));
    CHECK_FALSE(fs::exists(run));
    CHECK_FALSE(fs::exists(tmp / "run.failed"));
}

TEST_CASE("davn traffic usage errors exit 2 naming the argument", "[traffic][cli]") {
    TempDir tmp("davn-traffic");
    const auto out = (tmp / "run").string();
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"--density", "0", "--seed", "1"}, "invalid --density 0: must be a number above 0"},
        {{"--density", "-5", "--seed", "1"}, "invalid --density -5: must be a number above 0"},
        {{"--density", "10", "--seed", "1", "--aggressive", "1.5"},
         "invalid --aggressive 1.5: must lie in [0, 1]"},
        {{"--density", "10", "--seed", "1", "--emergency", "-0.1"},
         "invalid --emergency -0.1: must lie in [0, 1]"},
        {{"--density", "10", "--seed", "1", "--aggressive", "0.9", "--emergency", "0.2"},
         "invalid --aggressive 0.9 with --emergency 0.2: the shares sum above 1"},
        {{"--density", "10", "--seed", "1", "--duration", "3600.1"},
         "invalid --duration 3600.1 s: must be a positive multiple of the 0.4 s step"},
        {{"--density", "10", "--seed", "1", "--duration", "abc"},
         "invalid --duration 'abc': expected seconds as a non-negative decimal"},
        {{"--density", "10", "--seed", "1", "--warmup", "-4"},
         "invalid --warmup '-4': expected seconds as a non-negative decimal"},
        {{"--density", "10", "--seed", "1", "--warmup", "1"},
         "invalid --warmup 1 s: must be a non-negative multiple of the 0.4 s step"},
        {{"--density", "10", "--seed", "2147483648"},
         "invalid --seed 2147483648: SUMO takes seeds from 0 to 2147483647"},
        {{"--seed", "1"}, "--density"},
        {{"--density", "10"}, "--seed"},
        {{"--density", "ten", "--seed", "1"}, "--density"},
    };
    for (const auto& c : cases) {
        auto args = std::vector<std::string>{"traffic"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        args.insert(args.end(), {"-o", out});
        const auto r = run_davn(args);
        INFO(c.message);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(c.message));
        CHECK_FALSE(fs::exists(out));
    }
    const auto r = run_davn({"traffic", "--density", "10", "--seed", "1"});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("--output"));
}
