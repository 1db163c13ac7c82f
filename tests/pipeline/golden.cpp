// SPDX-License-Identifier: MIT
// Golden end to end: the SUMO-made fixture run through the CLI (ingest, then
// replay) must give the approved dataset dump. After a deliberate model or
// layout change, regenerate with DAVN_UPDATE_GOLDEN=1, review the diff of
// tests/pipeline/golden/, and bump model_version when values changed.
#include "formats/dump.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using davn::test::run_davn;

namespace {

// DAVN_UPDATE_GOLDEN=1 (exactly: "0" or "" leave it) rewrites the approved
// dump first; the comparison runs either way, so the case still asserts.
void check_golden(const std::string& dump, const fs::path& golden) {
    if (const char* u = std::getenv("DAVN_UPDATE_GOLDEN"); u != nullptr && std::string(u) == "1") {
        davn::test::write_file(golden, dump);
        WARN("rewrote " << golden.string());
    }
    REQUIRE(fs::exists(golden));
    const auto approved = davn::test::read_file(golden);
    // Compare line by line so a failure names the first line that differs.
    std::istringstream a(approved), b(dump);
    std::string la, lb;
    for (int line = 1; std::getline(a, la); ++line) {
        REQUIRE(std::getline(b, lb));
        INFO(golden.filename().string() << ":" << line);
        REQUIRE(lb == la);
    }
    CHECK_FALSE(std::getline(b, lb));
}

} // namespace

TEST_CASE("the fixture run replays to the approved dataset", "[pipeline][golden]") {
    davn::test::TempDir dir;
    const auto run = davn::test::source_dir() / "data/fixtures/ring-collision";
    auto r = run_davn({"ingest", run.string(), "-o", (dir / "trace.h5").string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    r = run_davn({"replay", (dir / "trace.h5").string(), "-o", (dir / "ds.h5").string(), "-q", "--per-vehicle"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    check_golden(davn::formats::dump_h5(dir / "ds.h5"),
                 davn::test::source_dir() / "tests/pipeline/golden/ring-collision.dataset.dump");

    SECTION("and the road-following variant to its own") {
        r = run_davn({"replay", (dir / "trace.h5").string(), "-o", (dir / "tan.h5").string(), "-q", "--config",
                      (davn::test::source_dir() / "data/configs/tangential.toml").string()});
        REQUIRE(r.status == 0);
        check_golden(davn::formats::dump_h5(dir / "tan.h5"),
                     davn::test::source_dir() / "tests/pipeline/golden/ring-collision.tangential.dump");
    }
}
