// SPDX-License-Identifier: MIT
// Scenario folders (traffic/scenario.hpp, docs/SCENARIOS.md): what a folder
// of SUMO inputs is read as, and the clear refusal of one that is not a
// scenario. The runs themselves are tests/traffic/scenario_runs.cpp's.
#include "common/error.hpp"
#include "common/sha256.hpp"
#include "traffic/scenario.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <set>

using namespace davn::traffic;
namespace fs = std::filesystem;
using davn::test::TempDir;
using davn::test::write_file;

namespace {

fs::path bundled(const char* name) { return davn::test::source_dir() / "data/scenarios" / name; }


// A folder with these files, each holding a line naming itself.
void make_files(const TempDir& dir, std::initializer_list<const char*> names) {
    for (const char* n : names) {
        fs::create_directories((dir / n).parent_path());
        write_file(dir / n, fmt::format("<!-- {} -->\n", n));
    }
}

} // namespace

TEST_CASE("the bundled scenarios are read as their files say", "[traffic][scenario]") {
    const auto ring = load_scenario(bundled("ring"));
    CHECK(ring.name == "ring");
    CHECK(ring.network == NetworkKind::plain);
    CHECK(ring.network_files == std::vector<std::string>{"ring.nod.xml", "ring.edg.xml"});
    CHECK(ring.demand == Demand::density);
    CHECK(ring.loop_edges == std::vector<std::string>{"north", "south"});
    REQUIRE(ring.loop_length_km);
    CHECK(*ring.loop_length_km == 4.002);
    // The arguments netconvert built the ring with before scenarios (the
    // report's network), now with the network's new name.
    CHECK(ring.netconvert_args ==
          std::vector<std::string>{"--node-files", "scenario/ring.nod.xml", "--edge-files", "scenario/ring.edg.xml",
                                   "--offset.disable-normalization", "true", "--no-internal-links", "true",
                                   "--no-turnarounds", "true", "--output-file", "network.net.xml"});
    CHECK_THAT(ring.replay, Catch::Contains("policy = \"report\""));
    CHECK_THAT(ring.replay, Catch::Contains("[trajectory]"));

    const auto highway = load_scenario(bundled("highway"));
    CHECK(highway.demand == Demand::scale);
    CHECK(highway.route_files == std::vector<std::string>{"highway.rou.xml"});
    CHECK(highway.additional_files == std::vector<std::string>{"highway.add.xml"});
    CHECK_FALSE(uses_default_vtypes(highway));

    const auto grid = load_scenario(bundled("grid"));
    CHECK(grid.network == NetworkKind::net);
    CHECK(grid.demand == Demand::rate);
    CHECK(grid.netconvert_args.empty());  // a .net.xml is used as it is
    CHECK(uses_default_vtypes(grid));

    const auto town = load_scenario(bundled("town"));
    CHECK(town.network == NetworkKind::osm);
    CHECK(town.demand == Demand::rate);
    REQUIRE(town.netconvert_args.size() >= 4);
    CHECK(town.netconvert_args[0] == "--osm-files");
    CHECK(town.netconvert_args[1] == "scenario/town.osm");
    CHECK(town.netconvert_args[3] == "${SUMO_HOME}/data/typemap/osmNetconvert.typ.xml");

    std::set<std::string> hashes{ring.sha256, highway.sha256, grid.sha256, town.sha256};
    CHECK(hashes.size() == 4);
}

TEST_CASE("a folder without scenario.toml is named and driven by its files", "[traffic][scenario]") {
    TempDir dir("davn-scenario");
    make_files(dir, {"road.nod.xml", "road.edg.xml", "cars.rou.xml"});
    auto s = load_scenario(dir.path());
    CHECK(s.name == "road");  // the network's name, whatever the folder's
    CHECK(s.demand == Demand::scale);  // it has routes
    fs::remove(dir / "cars.rou.xml");
    s = load_scenario(dir.path());
    CHECK(s.demand == Demand::rate);  // a bare network
    CHECK(s.netconvert_args == std::vector<std::string>{"--node-files", "scenario/road.nod.xml", "--edge-files",
                                                        "scenario/road.edg.xml", "--output-file", "network.net.xml"});
    make_files(dir, {"road.con.xml"});
    s = load_scenario(dir.path());
    CHECK(s.network_files == std::vector<std::string>{"road.nod.xml", "road.edg.xml", "road.con.xml"});
}

TEST_CASE("the scenario hash covers every file of the folder", "[traffic][scenario]") {
    TempDir dir("davn-scenario");
    make_files(dir, {"a.net.xml", "notes/readme.txt"});
    const auto h = load_scenario(dir.path()).sha256;
    CHECK(h.size() == 64);
    CHECK(load_scenario(dir.path()).sha256 == h);  // nothing else enters it
    write_file(dir / "notes/readme.txt", "changed\n");
    const auto h2 = load_scenario(dir.path()).sha256;
    CHECK(h2 != h);
    make_files(dir, {"extra.txt"});
    CHECK(load_scenario(dir.path()).sha256 != h2);
    // Hidden files and editors' backups are not the scenario's.
    const auto h3 = load_scenario(dir.path()).sha256;
    make_files(dir, {".swap", "a.net.xml~"});
    CHECK(load_scenario(dir.path()).sha256 == h3);
    // The same files elsewhere: the same hash (a run folder's copy).
    TempDir other("davn-scenario");
    for (const auto& f : load_scenario(dir.path()).files) {
        fs::create_directories((other / f).parent_path());
        fs::copy_file(dir / f, other / f);
    }
    CHECK(load_scenario(other.path()).sha256 == h3);
}

TEST_CASE("a linked file is the scenario's under its own name", "[traffic][scenario]") {
    TempDir dir("davn-scenario");
    make_files(dir, {"road/a.net.xml", "shared/types.add.xml"});
    fs::create_symlink(dir / "shared/types.add.xml", dir / "road/types.add.xml");
    const auto linked = load_scenario(dir / "road");
    CHECK(linked.files == std::vector<std::string>{"a.net.xml", "types.add.xml"});
    CHECK(linked.additional_files == std::vector<std::string>{"types.add.xml"});
    // The same bytes as a plain file: the same scenario.
    TempDir plain("davn-scenario");
    make_files(plain, {"a.net.xml"});
    fs::copy_file(dir / "road/a.net.xml", plain / "a.net.xml", fs::copy_options::overwrite_existing);
    fs::copy_file(dir / "shared/types.add.xml", plain / "types.add.xml");
    CHECK(load_scenario(plain.path()).sha256 == linked.sha256);
}

TEST_CASE("a folder that is not a scenario is refused, naming it", "[traffic][scenario][errors]") {
    TempDir dir("davn-scenario");
    const auto folder = dir.path().string();
    SECTION("no network") {
        make_files(dir, {"cars.rou.xml"});
        CHECK_THROWS_WITH(load_scenario(dir.path()),
                          fmt::format("scenario folder '{}' has no network: give one *.net.xml, a *.nod.xml with an "
                                      "*.edg.xml, or one *.osm file",
                                      folder));
    }
    SECTION("two networks") {
        make_files(dir, {"a.net.xml", "b.osm"});
        CHECK_THROWS_WITH(load_scenario(dir.path()), Catch::Contains("has more than one network ('a.net.xml', "
                                                                     "'b.osm')"));
    }
    SECTION("nodes without edges") {
        make_files(dir, {"a.nod.xml"});
        CHECK_THROWS_WITH(load_scenario(dir.path()), Catch::Contains("has 'a.nod.xml' but no *.edg.xml"));
    }
    SECTION("a file for a folder") {
        make_files(dir, {"a.net.xml"});
        CHECK_THROWS_WITH(load_scenario(dir / "a.net.xml"),
                          fmt::format("'{}' is a file, not a scenario folder: give the folder that holds it",
                                      (dir / "a.net.xml").string()));
    }
    SECTION("a loop length that is none") {
        make_files(dir, {"a.net.xml"});
        write_file(dir / "scenario.toml", "[demand]\nkind = \"density\"\nloop = [\"e\"]\nlength_km = -4.0\n");
        CHECK_THROWS_WITH(load_scenario(dir.path()),
                          Catch::StartsWith((dir / "scenario.toml").string() + ":4:") &&
                              Catch::Contains("'demand.length_km': must be a length in km above 0"));
    }
    SECTION("no such folder") {
        CHECK_THROWS_WITH(load_scenario(dir / "nowhere"),
                          fmt::format("cannot find scenario folder '{}'", (dir / "nowhere").string()));
    }
    SECTION("a misspelt key in scenario.toml, with its place and the nearest key") {
        make_files(dir, {"a.net.xml"});
        write_file(dir / "scenario.toml", "name = \"a\"\n[demand]\nkinds = \"rate\"\n");
        CHECK_THROWS_WITH(load_scenario(dir.path()),
                          Catch::StartsWith((dir / "scenario.toml").string() + ":3:") &&
                              Catch::Contains("unknown scenario key 'demand.kinds'") &&
                              Catch::Contains("demand.kind"));
    }
    SECTION("a demand kind that is none") {
        make_files(dir, {"a.net.xml"});
        write_file(dir / "scenario.toml", "[demand]\nkind = \"flows\"\n");
        CHECK_THROWS_WITH(load_scenario(dir.path()),
                          Catch::StartsWith((dir / "scenario.toml").string() + ":2:") &&
                              Catch::Contains("'demand.kind': must be \"density\", \"scale\" or \"rate\""));
    }
    SECTION("demand by density without a loop") {
        make_files(dir, {"a.net.xml"});
        write_file(dir / "scenario.toml", "[demand]\nkind = \"density\"\n");
        CHECK_THROWS_WITH(load_scenario(dir.path()), Catch::Contains("names no loop"));
    }
    SECTION("demand by scale without routes") {
        make_files(dir, {"a.net.xml"});
        write_file(dir / "scenario.toml", "[demand]\nkind = \"scale\"\n");
        CHECK_THROWS_WITH(load_scenario(dir.path()), Catch::Contains("has no *.rou.xml"));
    }
    SECTION("scenario.toml that is not TOML") {
        make_files(dir, {"a.net.xml"});
        write_file(dir / "scenario.toml", "name = \n");
        CHECK_THROWS_WITH(load_scenario(dir.path()), Catch::StartsWith((dir / "scenario.toml").string() + ":1:"));
    }
}

TEST_CASE("a parameter of another demand kind is refused, naming the one it takes", "[traffic][scenario][errors]") {
    const auto ring = load_scenario(bundled("ring"));
    CHECK_NOTHROW(check_demand(ring, {"density", "seed"}));
    CHECK_THROWS_AS(check_demand(ring, {"scale", "density", "seed"}), davn::UsageError);
    CHECK_THROWS_WITH(check_demand(ring, {"rate", "seed"}),
                      Catch::StartsWith("--rate does not apply to scenario 'ring'") &&
                          Catch::EndsWith("whose demand is by density: give --density"));
    CHECK_THROWS_WITH(check_demand(ring, {"seed"}),
                      Catch::StartsWith("missing --density: scenario 'ring'"));
    const auto highway = load_scenario(bundled("highway"));
    CHECK_NOTHROW(check_demand(highway, {"seed"}));  // scale defaults to 1
    CHECK_THROWS_WITH(check_demand(highway, {"seed", "aggressive"}),
                      Catch::StartsWith("--aggressive does not apply to scenario 'highway'") &&
                          Catch::EndsWith("whose demand is by scale: its routes' vehicle types say which vehicles "
                                          "are of which kind"));
    const auto town = load_scenario(bundled("town"));
    CHECK_THROWS_WITH(check_demand(town, {"seed"}), Catch::StartsWith("missing --rate: scenario 'town'"));
}
