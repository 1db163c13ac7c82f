// SPDX-License-Identifier: MIT
#include "common/error.hpp"
#include "common/sha256.hpp"
#include "ingest/fcd_check.hpp"
#include "traffic/manifest.hpp"
#include "traffic/routes.hpp"
#include "traffic/run.hpp"
#include "traffic/scenario.hpp"
#include "traffic/sumo.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

using namespace davn::traffic;
namespace fs = std::filesystem;

namespace {

// Two half rings as netconvert builds them from data/scenarios/ring: lane
// length 2001.17 m each (read off ring.net.xml).
std::vector<LoopEdge> test_ring() { return {{"north", 2001.17, 3}, {"south", 2001.17, 3}}; }

double ring_position(const Departure& d, const std::vector<LoopEdge>& ring) {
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

TEST_CASE("SplitMix64 reproduces the reference stream", "[traffic][routes]") {
    // Reference values: Vigna's splitmix64.c started from x = 0 (the first two
    // outputs, recomputed by hand in Python with 64-bit masking).
    davn::SplitMix64 rng(0);
    CHECK(rng.next() == 0xe220a8397b1dcdafULL);
    CHECK(rng.next() == 0x6e789e6aa1b965f4ULL);
}

TEST_CASE("unit_interval maps the top 53 bits to 0 <= u < 1", "[traffic][routes]") {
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

TEST_CASE("vehicle_count is round(density * length)", "[traffic][routes]") {
    // Hand calculations on the ring's 4.002 km: 75 * 4.002 = 300.15,
    // 25 * 4.002 = 100.05, 10 * 4.002 = 40.02, 100 * 4.002 = 400.2,
    // 0.125 * 4.002 = 0.50025; on 2.5 km, 10 * 2.5 = 25.
    CHECK(vehicle_count(75, 4.002) == 300);
    CHECK(vehicle_count(25, 4.002) == 100);
    CHECK(vehicle_count(10, 4.002) == 40);
    CHECK(vehicle_count(100, 4.002) == 400);
    CHECK(vehicle_count(0.125, 4.002) == 1);
    CHECK(vehicle_count(0.1, 4.002) == 0);  // 0.4002
    CHECK(vehicle_count(10, 2.5) == 25);
}

TEST_CASE("quotas are exact and sum to the total", "[traffic][routes]") {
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
          "[traffic][routes]") {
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
          "[traffic][routes]") {
    const auto ring = test_ring();
    const auto counts = vehicle_quotas(300, 0.15, 0.03);
    auto kinds = [&](std::uint64_t seed) {
        std::vector<VehicleKind> k;
        for (const auto& d : plan_routes(counts, seed, ring, 3).vehicles) {
            k.push_back(d.kind);
        }
        return k;
    };
    const auto slots = [&](std::uint64_t seed, VehicleKind kind) {
        std::vector<std::size_t> at;
        const auto k = kinds(seed);
        for (std::size_t i = 0; i < k.size(); ++i) {
            if (k[i] == kind) at.push_back(i);
        }
        return at;
    };
    // The slots of seeds 1 and 2, from an independent transcription (Python)
    // of SplitMix64 (common/random.hpp) and the Fisher-Yates of routes.hpp
    // over 45 aggressive, 9 emergency and 246 ordinary vehicles, in that order.
    CHECK(slots(1, VehicleKind::emergency) == std::vector<std::size_t>{20, 45, 77, 94, 116, 118, 131, 218, 284});
    CHECK(slots(2, VehicleKind::emergency) == std::vector<std::size_t>{20, 46, 85, 125, 137, 168, 173, 206, 224});
    const auto aggressive = slots(1, VehicleKind::aggressive);
    REQUIRE(aggressive.size() == 45);
    CHECK(std::vector<std::size_t>(aggressive.begin(), aggressive.begin() + 8) ==
          std::vector<std::size_t>{0, 1, 17, 43, 47, 50, 55, 60});
    CHECK(kinds(1) != kinds(2));
    CHECK(kinds(2) != kinds(3));
    // The shuffle does move kinds: not all aggressive drivers stay in front.
    const auto k1 = kinds(1);
    CHECK(std::count(k1.begin(), k1.begin() + 45, VehicleKind::aggressive) < 45);
}

TEST_CASE("routes_xml writes looping routes and every departure",
          "[traffic][routes]") {
    const auto ring = test_ring();
    const auto plan = plan_routes(vehicle_quotas(4, 0.25, 0.25), 3, ring, 3);
    const VehicleTypes types;
    const auto xml = routes_xml(plan, ring, 12, types);
    CHECK_THAT(xml, Catch::Contains(R"(<route id="loop_north" edges="north south" repeat="12"/>)"));
    CHECK_THAT(xml, Catch::Contains(R"(<route id="loop_south" edges="south north" repeat="12"/>)"));
    for (const auto& d : plan.vehicles) {
        CHECK_THAT(xml, Catch::Contains("<vehicle id=\"" + d.id + "\" type=\"" +
                                        vtype_id(types, d.kind) + "\""));
    }
    // Vehicle 3 of 4 is the second of lane 0's two vehicles on a 4002.34 m ring:
    // (1 + 0.5 / 3) * 2001.17 = 2334.70 m, i.e. 333.53 m into the second edge.
    CHECK_THAT(xml, Catch::Contains(R"(route="loop_south" depart="0.00" departLane="0" departPos="333.53")"));
}

TEST_CASE("validate names the bad argument", "[traffic]") {
    Parameters o;
    o.density_veh_per_km = 10;
    CHECK_NOTHROW(validate(o));
    auto expect = [](Parameters bad, const std::string& message) {
        CHECK_THROWS_MATCHES(validate(bad), davn::UsageError, Catch::Message(message));
    };
    auto b = o;
    b.density_veh_per_km = 0;
    expect(b, "invalid --density 0: must be a number above 0");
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
    expect(b, "invalid --duration 3600.1 s: must be a positive multiple of the 0.4 s step");
    b = o;
    b.duration_ms = 0;
    expect(b, "invalid --duration 0 s: must be a positive multiple of the 0.4 s step");
    b = o;
    b.warmup_ms = 100;
    expect(b, "invalid --warmup 0.1 s: must be a non-negative multiple of the 0.4 s step");
    b = o;
    b.seed = 2147483648u;
    expect(b, "invalid --seed 2147483648: SUMO takes seeds from 0 to 2147483647");
}

TEST_CASE("job_key changes with every input", "[traffic]") {
    RunInputs in{{Demand::density, 75, 1.0, 0.0, 1}, "SUMO 1.15.0", "abc"};
    const auto k = job_key(in);
    // sha256sum of the key text docs/TRAFFIC.md gives, for these inputs
    // (density 75 and the default shares as %.17g: 75, 0.14999999999999999,
    // 0.029999999999999999; duration 3600000 ms, warmup 0).
    CHECK(k == "75442d551958aacfda919db7cfbe007a8d359efa02377c6a9300b4dda69c6950");
    auto other = in;
    other.sumo_version = "SUMO 1.16.0";
    CHECK(k != job_key(other));
    other = in;
    other.scenario_sha256 = "abd";
    CHECK(k != job_key(other));
    other = in;
    other.parameters.seed = 2;
    CHECK(k != job_key(other));
    other = in;
    other.parameters.warmup_ms = 400;
    CHECK(k != job_key(other));
    other = in;
    other.parameters.aggressive_share = 0.2;
    CHECK(k != job_key(other));
    // The definition in docs/TRAFFIC.md, written out.
    CHECK(k == davn::sha256_hex("davn traffic job v4\nsumo SUMO 1.15.0\nscenario abc\ndensity 75\nseed 1\n"
                                "duration_ms 3600000\nwarmup_ms 0\nstep_ms 400\naggressive 0.14999999999999999\n"
                                "emergency 0.029999999999999999\n"));
}

TEST_CASE("read_manifest refuses folders whose run did not succeed", "[traffic]") {
    davn::test::TempDir tmp("davn-manifest");
    CHECK_THROWS_MATCHES(read_manifest(tmp.path()), davn::Error,
                         Catch::Message("cannot use run folder '" + tmp.path().string() +
                                        "': it has no manifest.json"));
    davn::test::write_file(tmp / "manifest.json", R"({"status": "failed"})");
    CHECK_THROWS_MATCHES(read_manifest(tmp.path()), davn::Error,
                         Catch::Message("cannot use run folder '" + tmp.path().string() +
                                        "': its manifest says status 'failed', not 'ok'"));
    davn::test::write_file(tmp / "manifest.json", R"({"status": )");
    CHECK_THROWS_WITH(read_manifest(tmp.path()), Catch::StartsWith("cannot parse '"));
    davn::test::write_file(tmp / "manifest.json", R"({"status": "ok", "format": "other/2"})");
    CHECK_THROWS_WITH(read_manifest(tmp.path()), Catch::EndsWith("its manifest has format 'other/2', not "
                                                                 "'davn-traffic-run/4'"));
    davn::test::write_file(tmp / "manifest.json", R"({"status": "ok", "format": "davn-traffic-run/1"})");
    CHECK_THROWS_WITH(read_manifest(tmp.path()), Catch::StartsWith("cannot read '"));
    // The recorded fixture is a good run: davn traffic --density 10 --seed 1 --duration 60.
    const auto m = read_manifest(davn::test::source_dir() / "data/fixtures/ring-small");
    CHECK(m.status == "ok");
    CHECK(m.inputs.parameters.density_veh_per_km == 10.0);
    CHECK(m.inputs.parameters.seed == 1);
    CHECK(m.inputs.parameters.duration_ms == 60'000);
    CHECK(m.inputs.sumo_version == "Eclipse SUMO sumo Version 1.15.0");
    CHECK(m.files.count("fcd.xml.gz") == 1);
}

TEST_CASE("a manifest reads back as written", "[traffic]") {
    davn::test::TempDir tmp("davn-manifest");
    Manifest m;
    m.status = "ok";
    m.inputs = {{Demand::density, 25, 1.0, 0.0, 5, 60'000, 800, 0.2, 0.05}, "SUMO x", "s"};
    m.job = job_key(m.inputs);
    m.vehicles = {100, 75, 20, 5};
    m.recording = Recording{150, 800, 60'400, 15000, 123, 633.8, 640.2};
    m.files = {{"fcd.xml.gz", "h"}};
    m.clock = "1970-01-01 00:00:00 UTC (libfaketime)";
    davn::test::write_file(tmp / "manifest.json", manifest_text(m));
    CHECK(manifest_text(read_manifest(tmp.path())) == manifest_text(m));
}

TEST_CASE("scan_fcd reads the recorded fixture", "[traffic][ingest]") {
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

TEST_CASE("scan_fcd sees a cut-off file", "[traffic][ingest]") {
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

TEST_CASE("sumo_version names the installed SUMO", "[traffic][sumo]") {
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
