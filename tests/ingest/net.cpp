// SPDX-License-Identifier: MIT
// The road of a SUMO network (D31): hand-written nets whose expected values
// are what the file says, netconvert's ring, and every bad-input message.
#include "common/error.hpp"
#include "ingest/net.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace fs = std::filesystem;
using davn::ingest::read_net_road;

namespace {

// Two edges of two and one lanes, an internal edge between them (left
// out), a lane shape with z coordinates (dropped) and one with a tab.
const char* const two_edges = R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
    <location netOffset="0.00,0.00" convBoundary="-10.50,-2.00,110.00,55.25" origBoundary="0,0,1,1"/>
    <edge id="a" from="n1" to="n2" priority="1">
        <lane id="a_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
        <lane id="a_1" index="1" speed="13.89" length="100.01" shape="0.00,1.60,0.00 50.00,1.70,2.50 100.00,1.60,0.00"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="13.89" length="3.00" shape="100.00,-1.60 103.00,0.00"/>
    </edge>
    <edge id="b" from="n2" to="n3" priority="1">
        <lane id="b_0" index="0" speed="8.33" length="55.13" shape="105.00,0.00	105.00,55.25"/>
    </edge>
    <junction id="n2" type="priority" x="100.00" y="0.00"/>
</net>
)";

fs::path write_net(const davn::test::TempDir& dir, const std::string& text) {
    const auto path = dir / "bad.net.xml";
    davn::test::write_file(path, text);
    return path;
}

// A net of one edge whose lane has the attributes `lane` (line 4 of the file).
std::string one_lane(const std::string& lane) {
    return "<net>\n  <location convBoundary=\"0,0,10,10\"/>\n  <edge id=\"e\">\n    <lane " + lane +
           "/>\n  </edge>\n</net>\n";
}

} // namespace

TEST_CASE("the road of a hand-written net: its non-internal lanes in file order, and its area", "[ingest][net]") {
    davn::test::TempDir dir;
    davn::test::write_file(dir / "two.net.xml", two_edges);
    const auto road = read_net_road(dir / "two.net.xml");
    CHECK(road.area_source == davn::Road::AreaSource::network);
    CHECK(road.area == davn::Area{-10.5, -2.0, 110.0, 55.25});
    REQUIRE(road.lanes.size() == 3);
    const davn::RoadLane a0{"a_0", "a", 0, 100.0, {0.0, 100.0}, {-1.6, -1.6}};
    const davn::RoadLane a1{"a_1", "a", 1, 100.01, {0.0, 50.0, 100.0}, {1.6, 1.7, 1.6}};
    const davn::RoadLane b0{"b_0", "b", 0, 55.13, {105.0, 105.0}, {0.0, 55.25}};
    CHECK(road.lanes[0] == a0);
    CHECK(road.lanes[1] == a1);
    CHECK(road.lanes[2] == b0);
}

TEST_CASE("the road of netconvert's ring", "[ingest][net]") {
    const auto road = read_net_road(davn::test::source_dir() / "data/fixtures/ring-small/ring.net.xml");
    // 2 edges x 3 lanes, lane 0 the outer one (radius 640.2 m, half a lap
    // 2001.17 m as netconvert measures it, docs/TRAFFIC.md).
    REQUIRE(road.lanes.size() == 6);
    CHECK(road.lanes[0].id == "north_0");
    CHECK(road.lanes[0].edge == "north");
    CHECK(road.lanes[5].id == "south_2");
    CHECK(road.lanes[5].index == 2);
    CHECK_THAT(road.lanes[0].length_m, Catch::WithinAbs(2001.17, 1e-9));
    // convBoundary of the file: the edges' centre lines, the middle lane's.
    CHECK(road.area == davn::Area{-637.0, -637.0, 637.0, 637.0});
    for (const auto& l : road.lanes) {
        INFO(l.id);
        CHECK(l.x_m.size() >= 2);
        CHECK(l.x_m.size() == l.y_m.size());
        // convBoundary bounds the edges' shapes; the outer lane lies one
        // lane width (3.2 m) beyond them.
        for (std::size_t i = 0; i < l.x_m.size(); ++i) {
            CHECK((l.x_m[i] >= -637.0 - 3.2 - 1e-9 && l.x_m[i] <= 637.0 + 3.2 + 1e-9));
            CHECK((l.y_m[i] >= -637.0 - 3.2 - 1e-9 && l.y_m[i] <= 637.0 + 3.2 + 1e-9));
        }
    }
}

TEST_CASE("a net that cannot give its road is refused with its place", "[ingest][net][errors]") {
    davn::test::TempDir dir;
    const auto bad = dir / "bad.net.xml";
    CHECK_THROWS_WITH(read_net_road(dir / "none.net.xml"),
                      "cannot read network '" + (dir / "none.net.xml").string() + "': no such file");
    write_net(dir, "<net>\n  <edge id=\"e\">\n    <lane id=\"e_0\" length=\"-3\"/>\n");
    CHECK_THROWS_WITH(read_net_road(bad), Catch::StartsWith("cannot parse XML at bad.net.xml:"));
    write_net(dir, "<routes>\n</routes>\n");
    CHECK_THROWS_WITH(read_net_road(bad),
                      "cannot read network at bad.net.xml:1:1: its root element is <routes>, not a SUMO network's <net>");
    write_net(dir, "<net>\n  <edge id=\"e\">\n    <lane id=\"e_0\" index=\"0\" length=\"1\" shape=\"0,0 1,0\"/>\n"
                   "  </edge>\n</net>\n");
    CHECK_THROWS_WITH(read_net_road(bad),
                      "cannot read network at bad.net.xml:1:1: it has no <location> with its convBoundary (the area)");
    write_net(dir, "<net>\n  <location convBoundary=\"0,0,10\"/>\n</net>\n");
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read the location at bad.net.xml:2:27: its convBoundary '0,0,10' is "
                                          "not four numbers xmin,ymin,xmax,ymax");
    write_net(dir, "<net>\n  <location convBoundary=\"0,0,10,x\"/>\n</net>\n");
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read the location at bad.net.xml:2:34: its convBoundary '0,0,10,x' "
                                          "is not four numbers xmin,ymin,xmax,ymax");
    write_net(dir, "<net>\n  <location convBoundary=\"5,0,1,1\"/>\n</net>\n");
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read the location at bad.net.xml:2:27: its convBoundary '5,0,1,1' "
                                          "has a minimum above its maximum");
    write_net(dir, "<net>\n  <location/>\n</net>\n");
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read the location at bad.net.xml:2:3: it has no convBoundary");
    // The lane's own attributes, each at the place of its value.
    write_net(dir, one_lane("id=\"e_0\" length=\"-3\""));
    CHECK_THROWS_WITH(read_net_road(bad),
                      "cannot read lane 'e_0' at bad.net.xml:4:28: its length '-3' is not a positive number");
    write_net(dir, one_lane("id=\"e_0\" length=\"1\" index=\"x\""));
    CHECK_THROWS_WITH(read_net_road(bad),
                      "cannot read lane 'e_0' at bad.net.xml:4:38: its index 'x' is not a whole number from 0");
    write_net(dir, one_lane("id=\"e_0\" length=\"1\" index=\"0\""));
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read lane 'e_0' at bad.net.xml:4:5: it has no shape");
    write_net(dir, one_lane("id=\"e_0\" length=\"1\" index=\"0\" shape=\"0,0 1,0 2,1e\""));
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read lane 'e_0' at bad.net.xml:4:56: its shape has '2,1e' where a "
                                          "point x,y or x,y,z belongs");
    write_net(dir, one_lane("id=\"e_0\" length=\"1\" index=\"0\" shape=\"0,0,0,0 1,0\""));
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read lane 'e_0' at bad.net.xml:4:48: its shape has '0,0,0,0' where "
                                          "a point x,y or x,y,z belongs");
    write_net(dir, one_lane("id=\"e_0\" length=\"1\" index=\"0\" shape=\"0,0\""));
    CHECK_THROWS_WITH(read_net_road(bad),
                      "cannot read lane 'e_0' at bad.net.xml:4:48: its shape '0,0' has 1 point; a lane has at least 2");
    write_net(dir, one_lane("length=\"1\""));
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read a lane of edge 'e' at bad.net.xml:4:5: it has no id");
    write_net(dir, "<net>\n  <edge>\n  </edge>\n</net>\n");
    CHECK_THROWS_WITH(read_net_road(bad), "cannot read an edge at bad.net.xml:2:3: it has no id");
}
