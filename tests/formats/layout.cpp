// SPDX-License-Identifier: MIT
// The layouts' C++ column tables against their JSON descriptions, and what
// opening a file of the wrong kind says.
#include "common/error.hpp"
#include "formats/dataset.hpp"
#include "formats/h5.hpp"
#include "formats/layout.hpp"
#include "formats/trace.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

namespace fs = std::filesystem;
using namespace davn::formats;

TEST_CASE("each layout's column table matches its JSON description", "[formats][layout]") {
    CHECK_NOTHROW(check_table(layout(trace_layout), trace_table()));
    CHECK_NOTHROW(check_table(layout(dataset_layout), dataset_table()));
    // The layouts the reader reads: dataset-v1 with its bools, no scale copies.
    for (const auto v : dataset_layouts) {
        INFO(v);
        CHECK_NOTHROW(check_table(layout(v), dataset_table(v)));
        CHECK(dataset_table(v).columns.size() == layout(v).datasets.size());
    }
    // The trace layouts the reader reads: trace-v1 without the road.
    for (const auto v : trace_layouts) {
        INFO(v);
        CHECK_NOTHROW(check_table(layout(v), trace_table(v)));
        CHECK(trace_table(v).columns.size() == layout(v).datasets.size());
    }
    CHECK(trace_layout == std::string("trace-v2"));
    CHECK(trace_table("trace-v2").columns.size() == trace_table("trace-v1").columns.size() + 8);
    CHECK_THROWS_WITH(check_table(layout("trace-v1"), trace_table("trace-v2")),
                      Catch::Contains("/road/lane_offset is in the table but not described"));
    CHECK(dataset_layout == std::string("dataset-v2"));
    CHECK(dataset_table("dataset-v2").columns.size() == dataset_table("dataset-v1").columns.size() + 5);
    CHECK_THROWS_WITH(check_table(layout("dataset-v1"), dataset_table("dataset-v2")),
                      Catch::Contains("/details/time is in the table but not described") &&
                          Catch::Contains("@per_vehicle is flag in the table but bool in the description"));
    CHECK(trace_table().columns.size() == layout(trace_layout).datasets.size());
    CHECK(dataset_table().columns.size() == layout(dataset_layout).datasets.size());
    CHECK(trace_table().attributes.size() == layout(trace_layout).attributes.size());
    CHECK(dataset_table().attributes.size() == layout(dataset_layout).attributes.size());
}

TEST_CASE("a table that drifts from its description is refused with every difference", "[formats][layout]") {
    auto table = trace_table();
    auto& c = table.columns;
    c.erase(c.begin());                              // /records/vehicle missing
    c.push_back({"/records/slope", h5::Type::float64});  // not described
    c.front().type = h5::Type::float32;              // /records/x with another dtype
    table.attributes.back().required = true;         // a traffic attribute made required
    table.attributes.erase(table.attributes.begin());  // @schema_version missing
    CHECK_THROWS_WITH(check_table(layout(trace_layout), table),
                      "the C++ table of trace-v2 disagrees with schemas/trace-v2.json: /records/x is float32 in the "
                      "table but float64 in the description; /records/slope is in the table but not described; "
                      "/records/vehicle is described but not in the table; @traffic_scenario_replay is string in the "
                      "table but string (optional) in the description; @schema_version is described but not in the "
                      "table");
}

TEST_CASE("opening a file of the wrong kind says what it is", "[formats][layout][errors]") {
    davn::test::TempDir dir;
    const auto fixture = davn::test::source_dir() / "data/fixtures/ring-small/fcd.xml.gz";
    const auto fcd = dir / "fcd.xml";
    davn::test::write_file(fcd, "<?xml version=\"1.0\"?>\n<fcd-export>\n</fcd-export>\n");
    CHECK_THROWS_WITH(open_layout(fcd, trace_layout),
                      "'" + fcd.string() + "' is not a trace but SUMO FCD XML: make a trace of it first with 'davn "
                      "ingest " + fcd.string() + " -o TRACE.h5'");
    CHECK_THROWS_WITH(open_layout(fixture, trace_layout), Catch::Contains("is not a trace but gzip data"));
    davn::test::write_file(dir / "notes.txt", "plain words");
    CHECK_THROWS_WITH(open_layout(dir / "notes.txt", dataset_layout),
                      "cannot read '" + (dir / "notes.txt").string() + "' as a dataset: it is not an HDF5 file");
    CHECK_THROWS_WITH(open_layout(dir / "missing.h5", trace_layout),
                      "cannot open '" + (dir / "missing.h5").string() + "': no such file");
    {
        auto f = h5::File::create(dir / "ds.h5");
        f.root().set_attr("schema_version", "dataset-v1");
        f.close();
        auto g = h5::File::create(dir / "plain.h5");
        g.close();
    }
    CHECK_THROWS_WITH(open_layout(dir / "ds.h5", trace_layout),
                      "'" + (dir / "ds.h5").string() + "' is a dataset (dataset-v1), not a trace: replay takes a trace "
                      "made by 'davn ingest'");
    CHECK_THROWS_WITH(open_layout(dir / "plain.h5", trace_layout),
                      "cannot read '" + (dir / "plain.h5").string() + "' as a trace: it is HDF5 but declares no davn "
                      "layout");
    // A dataset-v1 file is a dataset the reader reads, though not of the layout written now.
    CHECK_NOTHROW(open_layout(dir / "ds.h5", dataset_layouts));
    CHECK_THROWS_WITH(open_layout(dir / "ds.h5", dataset_layout),
                      "cannot read '" + (dir / "ds.h5").string() + "' as a dataset: its layout is dataset-v1, this "
                      "build reads dataset-v2");
}
