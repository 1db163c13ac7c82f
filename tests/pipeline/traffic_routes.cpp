// SPDX-License-Identifier: MIT
#include "common/error.hpp"
#include "ingest/fcd_check.hpp"
#include "pipeline/routes.hpp"
#include "pipeline/traffic.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

using namespace davn::pipeline;
namespace fs = std::filesystem;

namespace {

// Two half rings as netconvert builds them from data/scenarios/ring: lane
// length 2001.17 m each (read off ring.net.xml).
std::vector<RingEdge> test_ring() { return {{"north", 2001.17}, {"south", 2001.17}}; }

double ring_position(const Departure& d, const std::vector<RingEdge>& ring) {
    double s = d.pos_m;
    for (std::size_t i = 0; i < d.edge; ++i) {
        s += ring[i].length_m;
    }
    return s;
}

int count_kind(const RoutePlan& p, VehicleKind k) {
    return static_cast<int>(std::count_if(p.vehicles.begin(), p.vehicles.end(),
                                          [k](const Departure& d) { return d.kind == k; }));
}

} // namespace

TEST_CASE("SplitMix64 reproduces the reference stream", "[pipeline][traffic][routes]") {
    // Reference values: Vigna's splitmix64.c started from x = 0 (the first two
    // outputs, recomputed by hand in Python with 64-bit masking).
    davn::SplitMix64 rng(0);
    CHECK(rng.next() == 0xe220a8397b1dcdafULL);
    CHECK(rng.next() == 0x6e789e6aa1b965f4ULL);
}

TEST_CASE("unit_interval maps the top 53 bits to 0 <= u < 1", "[pipeline][traffic][routes]") {
    davn::SplitMix64 a(42), b(42);
    for (int i = 0; i < 1000; ++i) {
        const double u = davn::unit_interval(a.next());
        const auto x = b.next();
        CHECK(u >= 0.0);
        CHECK(u < 1.0);
        // (x >> 11) * 2^-53 by definition (D7's mapping).
        CHECK(u == static_cast<double>(x >> 11) / 9007199254740992.0);
    }
    CHECK(davn::unit_interval(~std::uint64_t{0}) < 1.0);  // (2^53 - 1) / 2^53
}

TEST_CASE("vehicle_count is round(density * 4.002)", "[pipeline][traffic][routes]") {
    // Hand calculations: 75 * 4.002 = 300.15, 25 * 4.002 = 100.05,
    // 10 * 4.002 = 40.02, 100 * 4.002 = 400.2, 0.125 * 4.002 = 0.50025.
    CHECK(vehicle_count(75) == 300);
    CHECK(vehicle_count(25) == 100);
    CHECK(vehicle_count(10) == 40);
    CHECK(vehicle_count(100) == 400);
    CHECK(vehicle_count(0.125) == 1);
    CHECK(vehicle_count(0.1) == 0);  // 0.4002
}

TEST_CASE("quotas are exact and sum to the total", "[pipeline][traffic][routes]") {
    // Hand calculations: 0.15 * 300 = 45, 0.03 * 300 = 9; 0.15 * 40 = 6,
    // 0.03 * 40 = 1.2 -> 1; 0.15 * 100 = 15, 0.03 * 100 = 3.
    const auto c300 = vehicle_quotas(300, 0.15, 0.03);
    CHECK(c300.aggressive == 45);
    CHECK(c300.emergency == 9);
    CHECK(c300.ordinary == 246);
    const auto c40 = vehicle_quotas(40, 0.15, 0.03);
    CHECK(c40.aggressive == 6);
    CHECK(c40.emergency == 1);
    CHECK(c40.ordinary == 33);
    // Both shares 0.5 of 3 round up to 2 each: emergency gets what is left.
    const auto c3 = vehicle_quotas(3, 0.5, 0.5);
    CHECK(c3.aggressive == 2);
    CHECK(c3.emergency == 1);
    CHECK(c3.ordinary == 0);
    // 0.35 * 90 = 31.5 -> 32, though the binary product is 31.4999...
    CHECK(vehicle_quotas(90, 0.35, 0.0).aggressive == 32);
    // 0.15 * 70 = 10.5 -> 11 and 0.03 * 50 = 1.5 -> 2: halves round up.
    CHECK(vehicle_quotas(70, 0.15, 0.0).aggressive == 11);
    CHECK(vehicle_quotas(50, 0.0, 0.03).emergency == 2);
    const auto all = vehicle_quotas(7, 1.0, 0.0);
    CHECK(all.aggressive == 7);
    CHECK(all.ordinary == 0);
}

TEST_CASE("plan_routes places the quotas on evenly spaced slots over ring and lanes",
          "[pipeline][traffic][routes]") {
    const auto ring = test_ring();
    const double circumference = 2 * 2001.17;
    const int n = GENERATE(1, 2, 4, 40, 100, 300, 401, 601);
    const auto counts = vehicle_quotas(n, 0.15, 0.03);
    const auto plan = plan_routes(counts, 7, ring, 3);

    REQUIRE(plan.vehicles.size() == static_cast<std::size_t>(n));
    CHECK(count_kind(plan, VehicleKind::aggressive) == counts.aggressive);
    CHECK(count_kind(plan, VehicleKind::emergency) == counts.emergency);
    CHECK(count_kind(plan, VehicleKind::ordinary) == counts.ordinary);

    std::set<std::string> ids;
    std::map<int, int> per_lane;
    std::map<int, std::vector<double>> positions;
    const double spacing = circumference / n;
    for (std::size_t k = 0; k < plan.vehicles.size(); ++k) {
        const auto& d = plan.vehicles[k];
        ids.insert(d.id);
        ++per_lane[d.lane];
        positions[d.lane].push_back(ring_position(d, ring));
        CHECK(d.lane == static_cast<int>(k % 3));
        REQUIRE(d.edge < ring.size());
        CHECK(d.pos_m >= 0.0);
        CHECK(d.pos_m < ring[d.edge].length_m);
        if (n % 3 == 0) {
            // With equal lanes, slot k at (k + 1/2) C / N along the ring.
            CHECK_THAT(ring_position(d, ring),
                       Catch::WithinAbs((static_cast<double>(k) + 0.5) * spacing, 1e-9));
        }
    }
    CHECK(ids.size() == plan.vehicles.size());
    // On each lane the gaps are all C / n_lane, the one across the ring's start included.
    for (auto& [lane, pos] : positions) {
        std::sort(pos.begin(), pos.end());
        const double gap = circumference / static_cast<double>(pos.size());
        for (std::size_t i = 0; i < pos.size(); ++i) {
            const double next = i + 1 < pos.size() ? pos[i + 1] : pos.front() + circumference;
            INFO("n " << n << " lane " << lane << " vehicle " << i);
            CHECK_THAT(next - pos[i], Catch::WithinAbs(gap, 1e-9));
        }
    }
    // Lanes differ by at most one vehicle.
    int lo = n, hi = 0;
    for (int lane = 0; lane < 3; ++lane) {
        lo = std::min(lo, per_lane[lane]);
        hi = std::max(hi, per_lane[lane]);
    }
    CHECK(hi - lo <= 1);
}

TEST_CASE("plan_routes is deterministic per seed and differs across seeds",
          "[pipeline][traffic][routes]") {
    const auto ring = test_ring();
    const auto counts = vehicle_quotas(300, 0.15, 0.03);
    auto kinds = [&](std::uint64_t seed) {
        std::vector<VehicleKind> k;
        for (const auto& d : plan_routes(counts, seed, ring, 3).vehicles) {
            k.push_back(d.kind);
        }
        return k;
    };
    CHECK(kinds(1) == kinds(1));
    CHECK(kinds(1) != kinds(2));
    CHECK(kinds(2) != kinds(3));
    // The shuffle does move kinds: not all aggressive drivers stay in front.
    const auto k1 = kinds(1);
    CHECK(std::count(k1.begin(), k1.begin() + 45, VehicleKind::aggressive) < 45);
}

TEST_CASE("routes_xml writes looping routes and every departure",
          "[pipeline][traffic][routes]") {
    const auto ring = test_ring();
    const auto plan = plan_routes(vehicle_quotas(4, 0.25, 0.25), 3, ring, 3);
    const auto xml = routes_xml(plan, ring, 12);
    CHECK_THAT(xml, Catch::Contains(R"(<route id="loop_north" edges="north south" repeat="12"/>)"));
    CHECK_THAT(xml, Catch::Contains(R"(<route id="loop_south" edges="south north" repeat="12"/>)"));
    for (const auto& d : plan.vehicles) {
        CHECK_THAT(xml, Catch::Contains("<vehicle id=\"" + d.id + "\" type=\"" +
                                        std::string(vtype_id(d.kind)) + "\""));
    }
    // Vehicle 3 of 4 is the second of lane 0's two vehicles on a 4002.34 m ring:
    // (1 + 0.5 / 3) * 2001.17 = 2334.70 m, i.e. 333.53 m into the second edge.
    CHECK_THAT(xml, Catch::Contains(R"(route="loop_south" depart="0.00" departLane="0" departPos="333.53")"));
}

TEST_CASE("parse_seconds_ms reads decimals exactly", "[pipeline][traffic]") {
    CHECK(parse_seconds_ms("3600", "--duration") == 3'600'000);
    CHECK(parse_seconds_ms("60.4", "--duration") == 60'400);
    CHECK(parse_seconds_ms("0.4", "--duration") == 400);
    CHECK(parse_seconds_ms("3600.000", "--duration") == 3'600'000);
    CHECK(parse_seconds_ms("0", "--warmup") == 0);
    CHECK_THROWS_MATCHES(parse_seconds_ms("-4", "--warmup"), davn::UsageError,
                         Catch::Message("invalid --warmup '-4': expected seconds as a "
                                        "non-negative decimal"));
    CHECK_THROWS_MATCHES(parse_seconds_ms("1e3", "--duration"), davn::UsageError,
                         Catch::Message("invalid --duration '1e3': expected seconds as a "
                                        "non-negative decimal"));
    CHECK_THROWS_MATCHES(parse_seconds_ms("0.0004", "--duration"), davn::UsageError,
                         Catch::Message("invalid --duration '0.0004': finer than a millisecond"));
    CHECK_THROWS_AS(parse_seconds_ms("1.2.3", "--duration"), davn::UsageError);
    CHECK_THROWS_AS(parse_seconds_ms("", "--duration"), davn::UsageError);
}

TEST_CASE("validate names the bad argument", "[pipeline][traffic]") {
    TrafficOptions o;
    o.density_veh_per_km = 10;
    o.run_dir = "/tmp/never-written";
    CHECK_NOTHROW(validate(o));
    auto expect = [](TrafficOptions bad, const std::string& message) {
        CHECK_THROWS_MATCHES(validate(bad), davn::UsageError, Catch::Message(message));
    };
    auto b = o;
    b.density_veh_per_km = 0;
    expect(b, "invalid --density 0: must be a number above 0");
    b = o;
    b.density_veh_per_km = 0.1;
    expect(b, "invalid --density 0.1: gives no vehicle on the 4.002 km ring");
    b = o;
    b.aggressive_share = 1.5;
    expect(b, "invalid --aggressive 1.5: must lie in [0, 1]");
    b = o;
    b.emergency_share = -0.1;
    expect(b, "invalid --emergency -0.1: must lie in [0, 1]");
    b = o;
    b.aggressive_share = 0.8;
    b.emergency_share = 0.3;
    expect(b, "invalid --aggressive 0.8 with --emergency 0.3: the shares sum above 1");
    b = o;
    b.duration_ms = 3'600'100;
    expect(b, "invalid --duration 3600.10 s: must be a positive multiple of the 0.4 s step");
    b = o;
    b.duration_ms = 0;
    expect(b, "invalid --duration 0.00 s: must be a positive multiple of the 0.4 s step");
    b = o;
    b.warmup_ms = 100;
    expect(b, "invalid --warmup 0.10 s: must be a non-negative multiple of the 0.4 s step");
}

TEST_CASE("scenario_hash follows the scenario files", "[pipeline][traffic]") {
    davn::test::TempDir tmp("davn-scenario");
    const auto src = default_scenario_dir();
    for (const char* f : {"ring.nod.xml", "ring.edg.xml", "vtypes.add.xml"}) {
        fs::copy_file(src / f, tmp.path() / f);
    }
    const auto h = scenario_hash(src);
    CHECK(h.size() == 64);
    CHECK(scenario_hash(tmp.path()) == h);
    davn::test::write_file(tmp / "vtypes.add.xml",
                           davn::test::read_file(tmp / "vtypes.add.xml") + "\n");
    CHECK(scenario_hash(tmp.path()) != h);
    fs::remove(tmp / "ring.nod.xml");
    CHECK_THROWS_AS(scenario_hash(tmp.path()), davn::Error);
}

TEST_CASE("traffic_job_key changes with every input", "[pipeline][traffic]") {
    TrafficOptions o;
    o.density_veh_per_km = 75;
    o.seed = 1;
    const auto k = traffic_job_key(o, "SUMO 1.15.0", "abc");
    CHECK(k == traffic_job_key(o, "SUMO 1.15.0", "abc"));
    CHECK(k != traffic_job_key(o, "SUMO 1.16.0", "abc"));
    CHECK(k != traffic_job_key(o, "SUMO 1.15.0", "abd"));
    auto o2 = o;
    o2.seed = 2;
    CHECK(k != traffic_job_key(o2, "SUMO 1.15.0", "abc"));
    o2 = o;
    o2.warmup_ms = 400;
    CHECK(k != traffic_job_key(o2, "SUMO 1.15.0", "abc"));
    o2 = o;
    o2.run_dir = "/elsewhere";  // where a run goes is not one of its inputs
    CHECK(k == traffic_job_key(o2, "SUMO 1.15.0", "abc"));
}

TEST_CASE("load_run_manifest refuses folders whose run did not succeed", "[pipeline][traffic]") {
    davn::test::TempDir tmp("davn-manifest");
    CHECK_THROWS_MATCHES(load_run_manifest(tmp.path()), davn::Error,
                         Catch::Message("cannot use run folder '" + tmp.path().string() +
                                        "': it has no manifest.json"));
    davn::test::write_file(tmp / "manifest.json", R"({"status": "failed"})");
    CHECK_THROWS_MATCHES(load_run_manifest(tmp.path()), davn::Error,
                         Catch::Message("cannot use run folder '" + tmp.path().string() +
                                        "': its manifest says status 'failed', not 'ok'"));
    davn::test::write_file(tmp / "manifest.json", R"({"status": )");
    CHECK_THROWS_WITH(load_run_manifest(tmp.path()), Catch::StartsWith("cannot parse '"));
    davn::test::write_file(tmp / "manifest.json", R"({"status": "ok", "seed": 3})");
    CHECK(load_run_manifest(tmp.path())["seed"] == 3);
    // The recorded fixture is a good run.
    CHECK(load_run_manifest(davn::test::source_dir() / "data/fixtures/ring-small")["status"] ==
          "ok");
}

TEST_CASE("scan_fcd reads the recorded fixture", "[pipeline][traffic][ingest]") {
    const auto dir = davn::test::source_dir() / "data/fixtures/ring-small";
    const auto s = davn::ingest::scan_fcd(dir / "fcd.xml.gz");
    // The fixture: davn traffic --density 10 --seed 1 --duration 60: 40
    // vehicles (round(10 * 4.002)), 150 steps of 0.4 s from 0 to 59.6 s.
    CHECK(s.closed);
    CHECK(s.intact);
    REQUIRE(s.times_ms.size() == 150);
    CHECK(s.times_ms.front() == 0);
    CHECK(s.times_ms.back() == 59'600);
    CHECK(std::all_of(s.vehicles.begin(), s.vehicles.end(), [](auto v) { return v == 40; }));
    CHECK(s.records == 150u * 40u);
    // Lane centres at 637 - 3.2 and 637 + 3.2 m (ring.edg.xml).
    CHECK_THAT(s.radius_min_m, Catch::WithinAbs(633.8, 0.1));
    CHECK_THAT(s.radius_max_m, Catch::WithinAbs(640.2, 0.1));
}

TEST_CASE("scan_fcd sees a cut-off file", "[pipeline][traffic][ingest]") {
    davn::test::TempDir tmp("davn-fcdscan");
    const auto plain = tmp / "cut.xml";
    davn::test::write_file(plain, "<fcd-export>\n<timestep time=\"0.00\">\n"
                                  "<vehicle id=\"v0\" x=\"637.00\" y=\"0.00\"/>\n"
                                  "</timestep>\n<timestep time=\"0.40\">\n<vehicle id=\"v0\" x=");
    auto s = davn::ingest::scan_fcd(plain);
    CHECK_FALSE(s.closed);
    REQUIRE(s.times_ms.size() == 2);
    CHECK(s.times_ms[1] == 400);
    CHECK(s.vehicles[0] == 1);
    CHECK(s.vehicles[1] == 0);  // the unfinished record does not count

    // The first half of the fixture's gzip stream: intact must turn false.
    const auto gz = davn::test::read_file(davn::test::source_dir() /
                                          "data/fixtures/ring-small/fcd.xml.gz");
    davn::test::write_file(tmp / "cut.xml.gz", gz.substr(0, gz.size() / 2));
    s = davn::ingest::scan_fcd(tmp / "cut.xml.gz");
    CHECK_FALSE(s.intact);
    CHECK_FALSE(s.closed);
    CHECK(s.times_ms.size() < 150);

    davn::test::write_file(tmp / "bad.xml", "<fcd-export><timestep time=\"x1\">");
    CHECK_THROWS_WITH(davn::ingest::scan_fcd(tmp / "bad.xml"),
                      "cannot read the time of timestep 1 in '" + (tmp / "bad.xml").string() + "'");
    CHECK_THROWS_AS(davn::ingest::scan_fcd(tmp / "missing.xml.gz"), davn::Error);
}

TEST_CASE("sumo_version names the installed SUMO", "[pipeline][traffic][sumo]") {
    // The Debian 12 package prints "Eclipse SUMO sumo Version 1.15.0" first.
    CHECK_THAT(sumo_version(), Catch::StartsWith("Eclipse SUMO sumo Version "));
    const char* before = std::getenv("DAVN_SUMO");
    const std::string saved = before != nullptr ? before : "";
    ::setenv("DAVN_SUMO", "/nonexistent/sumo", 1);
    CHECK_THROWS_WITH(sumo_version(), Catch::Contains("apt-get install sumo sumo-tools"));
    if (before != nullptr) {
        ::setenv("DAVN_SUMO", saved.c_str(), 1);
    } else {
        ::unsetenv("DAVN_SUMO");
    }
}
