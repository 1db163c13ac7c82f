// SPDX-License-Identifier: MIT
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

using davn::test::run_davn;

TEST_CASE("davn --version names the version and commit", "[cli]") {
    const auto r = run_davn({"--version"});
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("davn 0.") && Catch::Contains("(commit "));
}

TEST_CASE("davn --help lists the subcommands", "[cli]") {
    const auto r = run_davn({"--help"});
    CHECK(r.status == 0);
    for (const char* sub : {"traffic", "ingest", "replay", "validate", "inspect", "sweep"}) {
        CHECK_THAT(r.out, Catch::Contains(sub));
    }
}

TEST_CASE("usage errors exit 2", "[cli]") {
    SECTION("no subcommand") { CHECK(run_davn({}).status == 2); }
    SECTION("unknown subcommand") {
        const auto r = run_davn({"frobnicate"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("frobnicate"));
    }
    SECTION("unknown option") { CHECK(run_davn({"--no-such-option"}).status == 2); }
}
