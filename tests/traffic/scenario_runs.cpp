// SPDX-License-Identifier: MIT
// davn traffic over scenario folders other than the ring, with SUMO: each
// demand kind runs from the bare SUMO files a user brings, twice to the
// same bytes, and a bad folder fails naming the user's file.
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fmt/format.h>


namespace fs = std::filesystem;
using davn::test::read_file;
using davn::test::run_davn;
using davn::test::TempDir;
using davn::test::write_file;

namespace {

fs::path bundled(const char* name) { return davn::test::source_dir() / "data/scenarios" / name; }

// A 1 km two-lane road with one flow, in plain XML and nothing else.
void straight_road(const fs::path& dir, const std::string& route_edges = "east") {
    fs::create_directories(dir);
    write_file(dir / "road.nod.xml", R"(<nodes>
    <node id="w" x="0" y="0"/>
    <node id="e" x="1000" y="0"/>
</nodes>
)");
    write_file(dir / "road.edg.xml", R"(<edges>
    <edge id="east" from="w" to="e" numLanes="2" speed="27.78"/>
</edges>
)");
    write_file(dir / "road.rou.xml", fmt::format(R"(<routes>
    <route id="r" edges="{}"/>
    <flow id="f" route="r" begin="0" end="3600" vehsPerHour="1200" departLane="best" departSpeed="max"/>
</routes>
)",
                                                  route_edges));
}

nlohmann::json manifest(const fs::path& run) { return nlohmann::json::parse(read_file(run / "manifest.json")); }

// The FCD's vehicle records, as SUMO wrote them (its header aside).
std::string fcd_body(const fs::path& run) {
    const auto xml = davn::test::gunzip(read_file(run / "fcd.xml.gz"));
    return xml.substr(xml.find("<timestep"));
}

} // namespace

TEST_CASE("a folder of nodes, edges and flows runs with --scale, twice to the same bytes",
          "[traffic][scenario][sumo]") {
    TempDir tmp("davn-scenario-run");
    straight_road(tmp / "road");
    const auto a = run_davn({"traffic", "--scenario", (tmp / "road").string(), "--scale", "2", "--seed", "4",
                             "--duration", "60", "--warmup", "40", "-o", (tmp / "a").string()});
    INFO(a.err);
    REQUIRE(a.status == 0);
    CHECK_THAT(a.err, Catch::Contains("scenario 'road'"));
    const auto m = manifest(tmp / "a");
    CHECK(m["format"] == "davn-traffic-run/4");
    CHECK(m["scenario"]["name"] == "road");
    CHECK(m["scenario"]["network"] == "plain");
    CHECK(m["scenario"]["demand"] == "scale");
    CHECK(m["parameters"] == nlohmann::json::parse(
                                 R"({"scale": 2.0, "seed": 4, "duration_ms": 60000, "warmup_ms": 40000, "step_ms": 400})"));
    // SUMO's --scale 2 on 1200 veh/h: about 40 vehicles a minute, here on a
    // 1 km road after 40 s of warm-up; a run at scale 1 has fewer records.
    const auto records = m["recording"]["records"].get<std::uint64_t>();
    CHECK(records > 0);
    CHECK_THAT(read_file(tmp / "a/run.sumocfg"), Catch::Contains(R"(<scale value="2"/>)"));
    const auto b = run_davn({"traffic", "--scenario", (tmp / "road").string(), "--scale", "2", "--seed", "4",
                             "--duration", "60", "--warmup", "40", "-o", (tmp / "b").string()});
    REQUIRE(b.status == 0);
    CHECK(read_file(tmp / "a/fcd.xml.gz") == read_file(tmp / "b/fcd.xml.gz"));
    CHECK(manifest(tmp / "b")["job"] == m["job"]);
    const auto half = run_davn({"traffic", "--scenario", (tmp / "road").string(), "--scale", "1", "--seed", "4",
                                "--duration", "60", "--warmup", "40", "-o", (tmp / "c").string()});
    REQUIRE(half.status == 0);
    CHECK(manifest(tmp / "c")["recording"]["records"].get<std::uint64_t>() < records);
    CHECK(manifest(tmp / "c")["job"] != m["job"]);
}

TEST_CASE("a folder with only an OpenStreetMap file runs with --rate", "[traffic][scenario][sumo]") {
    TempDir tmp("davn-scenario-run");
    fs::create_directories(tmp / "osm");
    fs::copy_file(bundled("town") / "town.osm", tmp / "osm/map.osm");
    const std::vector<std::string> args{"traffic", "--scenario", (tmp / "osm").string(), "--rate", "900",
                                        "--seed", "2", "--duration", "60", "--warmup", "60"};
    auto first = args;
    first.insert(first.end(), {"-o", (tmp / "a").string()});
    const auto a = run_davn(first);
    INFO(a.err);
    REQUIRE(a.status == 0);
    const auto m = manifest(tmp / "a");
    CHECK(m["scenario"]["name"] == "map");
    CHECK(m["scenario"]["network"] == "osm");
    CHECK(m["scenario"]["demand"] == "rate");
    // 900 veh/h over the 120 s run: 30 trips, randomTrips.py's --insertion-rate;
    // the shares of D2 (0.15, 0.03) as exact quotas: round(4.5) = 5, round(0.9) = 1.
    CHECK(m["vehicles"]["total"] == 30);
    CHECK(m["vehicles"]["aggressive"] == 5);
    CHECK(m["vehicles"]["emergency"] == 1);
    const auto routes = read_file(tmp / "a/routes.rou.xml");
    std::size_t aggressive = 0;
    for (auto at = routes.find("type=\"aggressive\""); at != std::string::npos;
         at = routes.find("type=\"aggressive\"", at + 1))
        ++aggressive;
    CHECK(aggressive == 5);
    CHECK(m["recording"]["records"].get<std::uint64_t>() > 0);
    auto second = args;
    second.insert(second.end(), {"-o", (tmp / "b").string()});
    REQUIRE(run_davn(second).status == 0);
    CHECK(read_file(tmp / "a/routes.rou.xml") == read_file(tmp / "b/routes.rou.xml"));
    CHECK(fcd_body(tmp / "a") == fcd_body(tmp / "b"));
    CHECK(read_file(tmp / "a/fcd.xml.gz") == read_file(tmp / "b/fcd.xml.gz"));
}

TEST_CASE("bad scenarios fail naming the user's file", "[traffic][scenario][sumo][errors]") {
    TempDir tmp("davn-scenario-run");
    const auto traffic = [&](const fs::path& scenario, std::vector<std::string> demand) {
        std::vector<std::string> args{"traffic", "--scenario", scenario.string(), "--seed", "1", "--duration", "8",
                                      "-o", (tmp / "run").string()};
        args.insert(args.end(), demand.begin(), demand.end());
        return run_davn(args);
    };
    SECTION("a parameter of another demand kind, before SUMO starts") {
        const auto r = traffic(bundled("highway"), {"--density", "10"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("--density does not apply to scenario 'highway'") &&
                              Catch::Contains("give --scale"));
        CHECK_FALSE(fs::exists(tmp / "run.failed"));
    }
    SECTION("no network") {
        fs::create_directories(tmp / "empty");
        write_file(tmp / "empty/cars.rou.xml", "<routes/>\n");
        const auto r = traffic(tmp / "empty", {});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains(fmt::format("scenario folder '{}' has no network", (tmp / "empty").string())));
    }
    SECTION("two networks") {
        straight_road(tmp / "two");
        fs::copy_file(bundled("town") / "town.osm", tmp / "two/town.osm");
        const auto r = traffic(tmp / "two", {"--scale", "1"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("has more than one network"));
    }
    SECTION("an OpenStreetMap file netconvert rejects") {
        fs::create_directories(tmp / "bad-osm");
        write_file(tmp / "bad-osm/map.osm", "<osm version=\"0.6\">\n  <node id=\"1\" lat=\"50\" lon=\"8\">\n</osm>\n");
        const auto r = traffic(tmp / "bad-osm", {"--rate", "100"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("netconvert exited"));
        CHECK_THAT(r.err, Catch::Contains((tmp / "bad-osm/map.osm").string()));
        CHECK_THAT(r.err, !Catch::Contains(".tmp-"));
    }
    SECTION("a route over an edge the network lacks") {
        straight_road(tmp / "bad-route", "east nowhere");
        const auto r = traffic(tmp / "bad-route", {"--scale", "1"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("nowhere"));
        CHECK_THAT(r.err, Catch::Contains((tmp / "bad-route/road.rou.xml").string()));
        CHECK_THAT(r.err, !Catch::Contains(".tmp-"));
    }
    SECTION("a loop edge the network lacks, in a folder named scenario") {
        // The user's path is named as it is: "scenario/" in it is no run folder's.
        const auto folder = tmp / "my/scenario";
        fs::create_directories(folder.parent_path());
        fs::copy(bundled("ring"), folder, fs::copy_options::recursive);
        auto toml = read_file(folder / "scenario.toml");
        const std::string loop = "loop = [\"north\", \"south\"]";
        toml.replace(toml.find(loop), loop.size(), "loop = [\"north\", \"west\"]");
        write_file(folder / "scenario.toml", toml);
        const auto r = traffic(folder, {"--density", "10"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains(fmt::format("has no edge 'west', which demand.loop in '{}' names",
                                                      (folder / "scenario.toml").string())));
    }
    SECTION("a network that is not XML") {
        fs::create_directories(tmp / "bad-net");
        write_file(tmp / "bad-net/road.net.xml", "<net>\n  <edge id=\"e\">\n");
        const auto r = traffic(tmp / "bad-net", {"--rate", "100"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains((tmp / "bad-net/road.net.xml").string()));
        CHECK_THAT(r.err, !Catch::Contains(".tmp-"));
    }
}
