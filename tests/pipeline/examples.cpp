// SPDX-License-Identifier: MIT
// The user-facing examples run with Debian's python3-h5py on a dataset the
// pipeline made.
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

namespace fs = std::filesystem;
using davn::test::run;
using davn::test::run_davn;

namespace {

// Debian's Python, which has h5py, numpy and matplotlib (a python3 earlier
// on PATH may not).
const std::string python = "/usr/bin/python3";

} // namespace

TEST_CASE("examples load and plot a dataset made by the pipeline", "[pipeline][examples]") {
    davn::test::TempDir dir;
    const auto run_dir = davn::test::source_dir() / "data/fixtures/ring-collision";
    REQUIRE(run_davn({"ingest", run_dir.string(), "-o", (dir / "trace.h5").string()}).status == 0);
    REQUIRE(run_davn({"replay", (dir / "trace.h5").string(), "-o", (dir / "ds.h5").string(), "-q", "--per-vehicle"})
                .status == 0);
    const auto examples = davn::test::source_dir() / "examples";

    auto r = run(python, {(examples / "load_dataset.py").string(), (dir / "ds.h5").string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("4 UAVs, 9 features"));
    CHECK_THAT(r.out, Catch::Contains("mean_blocking_time"));
    CHECK_THAT(r.out, Catch::Contains("collision events"));

    r = run(python, {(examples / "plot_dataset.py").string(), (dir / "ds.h5").string(), "--trace",
                     (dir / "trace.h5").string(), "--step", "10", "--out", (dir / "p").string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    for (const char* name : {"p-scenario.png", "p-features.png"}) {
        const auto png = davn::test::read_file(dir / name);
        REQUIRE(png.size() > 1000);
        CHECK(png.substr(1, 3) == "PNG");
    }

    SECTION("the loader refuses a file of another layout") {
        r = run(python, {(examples / "load_dataset.py").string(), (dir / "trace.h5").string()});
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Catch::Contains("layout trace-v2, this loader reads dataset-v1"));
    }
}

TEST_CASE("the example placement writes a file that davn replays and scores", "[pipeline][examples][placement]") {
    davn::test::TempDir dir;
    const auto run_dir = davn::test::source_dir() / "data/fixtures/ring-collision";
    REQUIRE(run_davn({"ingest", run_dir.string(), "-o", (dir / "trace.h5").string()}).status == 0);
    const auto examples = davn::test::source_dir() / "examples";
    auto r = run(python, {(examples / "sector_policy.py").string(), (dir / "trace.h5").string(),
                          (dir / "sector.csv").string(), "--uavs", "3"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out == (dir / "sector.csv").string() + ": 100 steps x 3 UAVs\n");
    r = run_davn({"replay", (dir / "trace.h5").string(), "--trajectories", (dir / "sector.csv").string(), "-o",
                  (dir / "sector.h5").string(), "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    r = run_davn({"score", (dir / "sector.h5").string()});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("file sector.csv"));
    // A file's config has no ellipses to draw: the plot shows the positions.
    r = run(python, {(examples / "plot_dataset.py").string(), (dir / "sector.h5").string(), "--out",
                     (dir / "p").string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(davn::test::read_file(dir / "p-scenario.png").substr(1, 3) == "PNG");
}
