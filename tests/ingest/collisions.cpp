// SPDX-License-Identifier: MIT
#include "ingest/collisions.hpp"

#include "common/error.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using davn::ingest::parse_collisions;

TEST_CASE("collision output is read as written", "[ingest][collisions]") {
    const auto log = parse_collisions(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<collisions>\n"
        "    <collision time=\"12.40\" type=\"collision\" lane=\"e_1\" pos=\"40.50\" collider=\"v3\" victim=\"v7\" "
        "colliderType=\"aggr\" victimType=\"car\" colliderSpeed=\"20.00\" victimSpeed=\"15.50\"/>\n"
        "    <collision time=\"12.80\" collider=\"v3\" victim=\"v7\"/>\n"
        "</collisions>\n",
        "c.xml");
    REQUIRE(log.rows.size() == 2);
    CHECK(log.rows[0].time == 12.4);
    CHECK(log.rows[0].collider == "v3");
    CHECK(log.rows[0].victim == "v7");
    CHECK(log.rows[0].lane == "e_1");
    CHECK(log.rows[0].type == "collision");
    CHECK(log.rows[0].victim_speed == 15.5);
    CHECK(log.rows[0].where == "c.xml:3:5");
    CHECK(std::isnan(log.rows[1].pos));  // optional attributes absent
    CHECK(log.rows[1].type.empty());
}

TEST_CASE("an empty collision log is fine", "[ingest][collisions]") {
    CHECK(parse_collisions("<collisions/>\n", "c.xml").rows.empty());
}

TEST_CASE("bad collision files get a message naming their place", "[ingest][collisions][bad]") {
    CHECK_THROWS_WITH(parse_collisions("<fcd-export/>", "c.xml"),
                      "cannot read c.xml as collisions: wrong root element <fcd-export> at c.xml:1:1 (expected <collisions>)");
    CHECK_THROWS_WITH(parse_collisions("", "c.xml"), "cannot read c.xml as collisions: empty file");
    // column 27: the value of time on line 2
    CHECK_THROWS_WITH(parse_collisions("<collisions>\n  <collision time=\"x\" collider=\"a\" victim=\"b\"/>\n</collisions>",
                                       "c.xml"),
                      "cannot parse attribute 'time' of collision at c.xml:2:20: 'x' is not a finite number");
    CHECK_THROWS_WITH(parse_collisions("<collisions>\n  <collision time=\"1\" victim=\"b\"/>\n</collisions>", "c.xml"),
                      "cannot find attribute 'collider' of the collision at c.xml:2:3");
    // what SUMO leaves when killed: the root never closed
    CHECK_THROWS_WITH(parse_collisions("<collisions>\n  <collision time=\"1\" collider=\"a\" victim=\"b\"/>\n", "c.xml"),
                      "truncated collision file: c.xml ends at c.xml:3:1 inside an element");
}

TEST_CASE("emergency types come from vClass in the route files", "[ingest][collisions]") {
    davn::test::TempDir dir;
    davn::test::write_file(dir / "a.rou.xml",
                           "<routes><vType id=\"car\" vClass=\"passenger\"/><vType id=\"amb\" vClass=\"emergency\"/>"
                           "</routes>");
    davn::test::write_file(dir / "b.add.xml", "<additional><vType id=\"fire\" vClass=\"emergency\"/></additional>");
    CHECK(davn::ingest::emergency_types({dir / "a.rou.xml", dir / "b.add.xml"}) ==
          std::vector<std::string>{"amb", "fire"});
}
