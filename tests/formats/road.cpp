// SPDX-License-Identifier: MIT
// The road in a trace (trace-v2, D31): written and read back bit for bit,
// the vehicles' extent without a network, the content hash covering it, and
// what the validator says of a damaged one.
#include "formats/h5.hpp"
#include "formats/hash.hpp"
#include "formats/layout.hpp"
#include "formats/trace.hpp"
#include "formats/validate.hpp"
#include "ingest/fcd_reader.hpp"
#include "ingest/net.hpp"
#include "pipeline/validate.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

namespace fs = std::filesystem;
namespace h5 = davn::formats::h5;
using davn::formats::Violation;

namespace {

// Three steps of two vehicles.
const char* const fcd = R"(<fcd-export>
  <timestep time="0.00">
    <vehicle id="a" x="-12.5" y="3.25" speed="1.0"/>
    <vehicle id="b" x="40.0" y="-7.75" speed="2.0"/>
  </timestep>
  <timestep time="0.40">
    <vehicle id="a" x="-11.0" y="3.5" speed="1.0"/>
    <vehicle id="b" x="41.125" y="-8.0" speed="2.0"/>
  </timestep>
  <timestep time="0.80">
    <vehicle id="b" x="42.0" y="-6.0" speed="2.0"/>
  </timestep>
</fcd-export>
)";

// Values that a decimal round trip would not keep.
davn::Road a_road() {
    davn::Road r;
    r.area = {-0.1, -1e-300, 2.0 / 3.0, 1e6 + 0.3};
    r.lanes.push_back({"e_0", "e", 0, 10.1, {0.1, 0.2, 1.0 / 3.0}, {-0.3, 5e-324, 7.0}});
    r.lanes.push_back({"e_1", "e", 1, 10.2, {0.1, std::nextafter(0.2, 1.0)}, {3.2, 3.3}});
    r.lanes.push_back({"f_0", "f", 0, 99.0, {-5.0, 5.0}, {0.0, 0.0}});
    return r;
}

std::string write_trace(const fs::path& out, std::optional<davn::Road> road) {
    davn::ingest::FcdReader reader(davn::ingest::FcdReader::Text{fcd});
    davn::formats::TraceWriter writer(out);
    reader.read(writer);
    davn::formats::TraceWriter::Ending e;
    e.road = std::move(road);
    return writer.finish(reader, std::move(e));
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool has(const std::vector<Violation>& v, const std::string& where, const std::string& what) {
    return std::any_of(v.begin(), v.end(),
                       [&](const auto& e) { return e.where == where && e.what.find(what) != std::string::npos; });
}

std::string listing(const std::vector<Violation>& v) {
    std::string s;
    for (const auto& e : v) s += e.where + ": " + e.what + "\n";
    return s;
}

// Rewrites one dataset of a trace in place (its digest attribute, if any, stays).
template <class T> void rewrite(const fs::path& path, const std::string& dataset, const std::vector<T>& values) {
    auto f = h5::File::open_for_update(path);
    auto ds = f.root().open_dataset(dataset);
    ds.write(std::span<const T>(values));
    f.close();
}

// Stores the hashes of the file's content as it is now: a writer's mistake
// rather than damage, which only the reader's checks can see.
void rehash(const fs::path& path) {
    auto f = h5::File::open_for_update(path);
    davn::formats::store_hashes(f, davn::formats::layout(davn::formats::trace_layout), {});
    f.close();
}

// A trace without a network: no lanes, and the area is the extent of its
// `records` records, recomputed from the record columns.
void check_vehicles_area(const davn::formats::TraceReader& t, std::size_t records) {
    const auto road = t.road();
    REQUIRE(road.has_value());
    CHECK(road->area_source == davn::Road::AreaSource::vehicles);
    CHECK(road->lanes.empty());
    davn::formats::TraceRecords rec;
    t.read_steps(0, t.step_count(), rec);
    REQUIRE(rec.x.size() == records);
    const auto [x0, x1] = std::minmax_element(rec.x.begin(), rec.x.end());
    const auto [y0, y1] = std::minmax_element(rec.y.begin(), rec.y.end());
    CHECK(road->area == davn::Area{*x0, *y0, *x1, *y1});
}

} // namespace

TEST_CASE("the road a trace is given reads back bit for bit", "[formats][trace][road]") {
    davn::test::TempDir dir;
    const auto road = a_road();
    write_trace(dir / "t.h5", road);
    const davn::formats::TraceReader t(dir / "t.h5");
    CHECK(t.info().schema_version == "trace-v2");
    const auto back = t.road();
    REQUIRE(back.has_value());
    CHECK(*back == road);
    REQUIRE(back->lanes.size() == road.lanes.size());
    for (std::size_t r = 0; r < road.lanes.size(); ++r) {
        CHECK(same_bits(back->lanes[r].x_m, road.lanes[r].x_m));
        CHECK(same_bits(back->lanes[r].y_m, road.lanes[r].y_m));
        CHECK(same_bits({back->lanes[r].length_m}, {road.lanes[r].length_m}));
    }
    const auto& a = back->area;
    CHECK(same_bits({a.x_min_m, a.y_min_m, a.x_max_m, a.y_max_m}, {-0.1, -1e-300, 2.0 / 3.0, 1e6 + 0.3}));
    CHECK(davn::formats::check_layout(h5::File::open(dir / "t.h5")).empty());
}

TEST_CASE("without a network the area is the records' extent", "[formats][trace][road]") {
    davn::test::TempDir dir;
    write_trace(dir / "t.h5", std::nullopt);
    const davn::formats::TraceReader t(dir / "t.h5");
    check_vehicles_area(t, 5);
    CHECK(t.road()->area == davn::Area{-12.5, -8.0, 42.0, 3.5});  // the FCD's numbers
    CHECK(davn::formats::check_layout(h5::File::open(dir / "t.h5")).empty());
}

TEST_CASE("the content hash covers the road", "[formats][trace][road][hash]") {
    davn::test::TempDir dir;
    const auto base = write_trace(dir / "a.h5", a_road());
    CHECK(write_trace(dir / "same.h5", a_road()) == base);
    CHECK(davn::test::read_file(dir / "same.h5") == davn::test::read_file(dir / "a.h5"));
    auto moved = a_road();
    moved.lanes[1].y_m[0] = std::nextafter(moved.lanes[1].y_m[0], 10.0);  // one point, one ulp
    CHECK(write_trace(dir / "moved.h5", moved) != base);
    auto renamed = a_road();
    renamed.lanes[2].edge = "g";
    CHECK(write_trace(dir / "renamed.h5", renamed) != base);
    auto vehicles = a_road();
    vehicles.area_source = davn::Road::AreaSource::vehicles;
    CHECK(write_trace(dir / "source.h5", vehicles) != base);
    CHECK(write_trace(dir / "none.h5", std::nullopt) != base);
    // The hash the writer stored is the one computed from the file.
    CHECK(davn::formats::canonical_hash(dir / "moved.h5") == h5::File::open(dir / "moved.h5").root().attr_string("content_hash"));
}

TEST_CASE("validate names the dataset of a damaged road", "[formats][trace][road][validate][errors]") {
    davn::test::TempDir dir;
    const auto path = dir / "t.h5";
    const auto check = [&] {
        const auto v = davn::formats::check_file(path).violations;
        INFO(listing(v));
        return v;
    };
    SECTION("offsets that do not increase") {
        write_trace(path, a_road());
        rewrite<std::uint64_t>(path, "/road/lane_offset", {0, 3, 3, 7});
        const auto v = check();
        CHECK(has(v, "/road/lane_offset", "element 2 = 3 does not increase"));
        CHECK(has(v, "/@content_hash", "the file was damaged or changed after it was written"));
    }
    SECTION("offsets that end before the points do") {
        write_trace(path, a_road());
        rewrite<std::uint64_t>(path, "/road/lane_offset", {0, 3, 5, 6});
        CHECK(has(check(), "/road/lane_offset", "element 3 = 6 is not the size of /road/x (7)"));
    }
    SECTION("a point that is not a number") {
        write_trace(path, a_road());
        rewrite<double>(path, "/road/x", {0.1, 0.2, std::numeric_limits<double>::quiet_NaN(), 0.1, 0.2, -5, 5});
        CHECK(has(check(), "/road/x", "element 2 = nan is not finite"));
    }
    SECTION("an area source of another name") {
        write_trace(path, a_road());
        {
            auto f = h5::File::open_for_update(path);
            f.root().open_dataset("/road/area").set_attr("source", "river");
            f.close();
        }
        CHECK(has(check(), "/road/area@source", "is \"river\", expected \"network\" or \"vehicles\""));
    }
    SECTION("a lane of one point, the file's hashes made to agree") {
        write_trace(path, a_road());
        rewrite<std::uint64_t>(path, "/road/lane_offset", {0, 1, 5, 7});
        rehash(path);
        CHECK(davn::formats::check_file(path).violations.empty());  // the description cannot say it
        const auto r = davn::pipeline::validate_file(path);
        INFO(listing(r.violations));
        CHECK(has(r.violations, "/road", "/road/lane_offset gives lane 'e_0' 1 point; a lane has at least 2 points"));
        CHECK_THROWS_WITH(davn::formats::TraceReader(path),
                          "cannot read '" + path.string() +
                              "': /road/lane_offset gives lane 'e_0' 1 point; a lane has at least 2 points");
    }
    SECTION("an area whose minimum lies above its maximum") {
        write_trace(path, a_road());
        rewrite<double>(path, "/road/area", {1.0, 0.0, -1.0, 1.0});
        rehash(path);
        CHECK(has(davn::pipeline::validate_file(path).violations, "/road",
                  "/road/area [1, 0, -1, 1] has a minimum above its maximum"));
    }
}

// --- davn ingest: the road from --net or the run folder -----------------------

namespace {

fs::path fixture(const std::string& name) { return davn::test::source_dir() / "data" / "fixtures" / name; }

std::optional<davn::Road> road_of(const fs::path& trace) { return davn::formats::TraceReader(trace).road(); }

} // namespace

TEST_CASE("davn ingest --net gives the trace the network's road, the same bytes every time", "[formats][trace][road][cli]") {
    davn::test::TempDir dir;
    const auto fcd = fixture("ring-small") / "fcd.xml.gz";
    const auto net = fixture("ring-small") / "ring.net.xml";
    const auto a = dir / "a.h5", b = dir / "b.h5";
    const auto r = davn::test::run_davn({"ingest", fcd.string(), "--net", net.string(), "-o", a.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, !Catch::Contains("no network given"));
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // HDF5 timestamps have 1 s resolution
    REQUIRE(davn::test::run_davn({"ingest", fcd.string(), "--net", net.string(), "-o", b.string()}).status == 0);
    CHECK(davn::test::read_file(a) == davn::test::read_file(b));
    const auto road = road_of(a);
    REQUIRE(road.has_value());
    CHECK(*road == davn::ingest::read_net_road(net));
    CHECK(road->area_source == davn::Road::AreaSource::network);
    CHECK(road->lanes.size() == 6);
    // The run folder's ingest reads the same network (ring.net.xml, its name
    // before scenarios): the same road.
    REQUIRE(davn::test::run_davn({"ingest", fixture("ring-small").string(), "-o", (dir / "run.h5").string()}).status == 0);
    CHECK(road_of(dir / "run.h5") == road);
    const auto inspect = davn::test::run_davn({"inspect", a.string()});
    CHECK_THAT(inspect.out, Catch::Contains("road: 6 lanes on 2 edges, 1086 shape points\n"
                                            "  area x -637 to 637 m, y -637 to 637 m (source network: its convBoundary)"));
}

TEST_CASE("davn ingest without a network: the vehicles' extent, said once", "[formats][trace][road][cli]") {
    davn::test::TempDir dir;
    const auto out = dir / "t.h5";
    const auto r = davn::test::run_davn({"ingest", (fixture("ring-small") / "fcd.xml.gz").string(), "-o", out.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const davn::formats::TraceReader t(out);
    check_vehicles_area(t, 6000);  // the fixture's records
    const std::string said = "warning: no network given: the trace's area is the vehicles' extent, x -640.2 to 640.19 "
                             "m, y -640.19 to 640.19 m, and it has no lanes; give --net NET for the road\n";
    CHECK_THAT(r.err, Catch::Contains(said));
    CHECK(r.err.find("no network given") == r.err.rfind("no network given"));
}

TEST_CASE("a run folder's network is network.net.xml, or ring.net.xml in a folder made before", "[formats][trace][road]") {
    davn::test::TempDir dir;
    const auto run = dir / "run";
    fs::copy(fixture("ring-small"), run, fs::copy_options::recursive);
    REQUIRE(davn::test::run_davn({"ingest", run.string(), "-o", (dir / "legacy.h5").string()}).status == 0);
    // A network under the new name wins; here a copy with one lane less.
    const auto text = davn::test::read_file(run / "ring.net.xml");
    const auto cut = text.find("        <lane id=\"south_2\"");
    REQUIRE(cut != std::string::npos);
    davn::test::write_file(run / "network.net.xml", text.substr(0, cut) + text.substr(text.find('\n', cut) + 1));
    REQUIRE(davn::test::run_davn({"ingest", run.string(), "-o", (dir / "new.h5").string()}).status == 0);
    CHECK(road_of(dir / "legacy.h5")->lanes.size() == 6);
    CHECK(road_of(dir / "new.h5")->lanes.size() == 5);
    // Neither: the vehicles' extent, and the folder says so.
    fs::remove(run / "network.net.xml");
    fs::remove(run / "ring.net.xml");
    const auto r = davn::test::run_davn({"ingest", run.string(), "-o", (dir / "none.h5").string()});
    REQUIRE(r.status == 0);
    CHECK(road_of(dir / "none.h5")->area_source == davn::Road::AreaSource::vehicles);
    CHECK_THAT(r.err, Catch::Contains("warning: run folder '" + run.string() + "' holds no network (network.net.xml or "
                                      "ring.net.xml): the trace's area is the vehicles' extent"));
    // The three traces differ in their roads only, and so in their hashes.
    const auto hash = [&](const char* name) { return davn::formats::TraceReader(dir / name).info().content_hash; };
    CHECK(hash("legacy.h5") != hash("new.h5"));
    CHECK(hash("legacy.h5") != hash("none.h5"));
}
