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

TEST_CASE("every command-line error has the one davn: error: form", "[cli]") {
    struct Row {
        std::vector<std::string> args;
        std::string message;
    };
    const Row rows[] = {
        {{"sweep", "s.toml", "-j", "0"}, "davn: error: --jobs: Value 0 not in range 1 to 256; see 'davn sweep --help'\n"},
        {{"replay", "t.h5"}, "davn: error: --output is required; see 'davn replay --help'\n"},
        {{"replay", "-o", "d.h5"}, "davn: error: TRACE is required; see 'davn replay --help'\n"},
        {{"traffic", "--density", "abc", "--seed", "1", "-o", "x"},
         "davn: error: invalid --density 'abc': expected a number\n"},
        {{"frobnicate"}, "davn: error: unknown subcommand 'frobnicate'; see 'davn --help'\n"},
    };
    for (const auto& row : rows) {
        const auto r = run_davn(row.args);
        INFO(row.args.front());
        CHECK(r.status == 2);
        CHECK(r.err == row.message);  // one line, no help text after it
    }
}
