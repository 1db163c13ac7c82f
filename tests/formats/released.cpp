// SPDX-License-Identifier: MIT
// A file of each released layout, kept as released: it must keep
// validating, keep its content hash and keep loading, in C++ and Python.
// The files are a 8 s SUMO run at 10 veh/km, seed 1 (20 steps, 40
// vehicles), ingested, replayed with the report's config and released
// (trace repacked with gzip) by the davn that froze the layouts.
#include "formats/dataset.hpp"
#include "formats/trace.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>

namespace fs = std::filesystem;
using davn::test::run;
using davn::test::run_davn;

namespace {

fs::path released(const std::string& name) { return davn::test::source_dir() / "tests/formats/released" / name; }

} // namespace

TEST_CASE("each released layout's file validates with the content hash it was released with",
          "[formats][released]") {
    // The hashes `davn validate` printed when the files were made.
    const std::pair<const char*, const char*> files[] = {
        {"trace-v1.h5", "9e849b561dc0a33ea919e292d06c1413d17a726c9f894452ed3110af98505daa"},
        {"dataset-v1.h5", "aefcb0552e5c9b4a387feb68405cc2a23e2d2d9f372278ec5f8a0a2ec393525f"},
    };
    for (const auto& [name, hash] : files) {
        const auto r = run_davn({"validate", released(name).string()});
        INFO(name << "\n" << r.out << r.err);
        CHECK(r.status == 0);
        CHECK_THAT(r.out, Catch::Contains(fmt::format("content_hash {}", hash)));
        CHECK_THAT(r.out, Catch::Contains(fmt::format(": ok ({})", fs::path(name).stem().string())));
    }
}

TEST_CASE("the released trace-v1 file loads", "[formats][released]") {
    const davn::formats::TraceReader t(released("trace-v1.h5"));
    CHECK(t.step_count() == 20);
    CHECK(t.record_count() == 800);
    CHECK(t.info().vehicle_count == 40);
    CHECK(t.info().schema_version == "trace-v1");
    CHECK_FALSE(t.road().has_value());  // trace-v1 carries no road
    davn::formats::TraceRecords rec;
    t.read_steps(0, 20, rec);
    REQUIRE(rec.x.size() == 800);
    // Every vehicle on the ring's three lanes, 633.8-640.2 m from the centre.
    for (std::size_t i = 0; i < rec.x.size(); ++i) {
        const auto r = std::hypot(rec.x[i], rec.y[i]);
        CHECK((r > 633.0 && r < 641.0));
    }
}

TEST_CASE("the released dataset-v1 file loads, in C++ and with the example loader", "[formats][released]") {
    const davn::formats::DatasetReader d(released("dataset-v1.h5"));
    CHECK(d.steps() == 20);
    CHECK(d.info().uav_count == 4);
    CHECK(d.observation_features().size() == 9);
    const auto r = run("/usr/bin/python3", {(davn::test::source_dir() / "examples/load_dataset.py").string(),
                                            released("dataset-v1.h5").string()});
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("4 UAVs, 9 features"));
}
