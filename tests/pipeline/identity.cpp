// SPDX-License-Identifier: MIT
// A trace's identity is its data, not the day SUMO ran: the same SUMO job
// run twice gives FCD files that differ in their header's date, and traces
// and datasets with equal content hashes.
#include "formats/h5.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <chrono>
#include <thread>

namespace fs = std::filesystem;
using davn::test::run_davn;
using davn::test::TempDir;

namespace {

// The content hash `davn validate` recomputes and prints.
std::string validated_hash(const fs::path& file) {
    const auto r = run_davn({"validate", file.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::string key = "content_hash ";
    const auto at = r.out.find(key);
    REQUIRE(at != std::string::npos);
    return r.out.substr(at + key.size(), 64);
}

std::string root_attr(const fs::path& file, const char* name) {
    return davn::formats::h5::File::open(file).root().attr_string(name);
}

} // namespace

TEST_CASE("the same SUMO job run twice gives the same trace and dataset content hashes",
          "[pipeline][sumo][identity]") {
    TempDir dir("davn-identity");
    for (const char* n : {"1", "2"}) {
        const auto run = dir / fmt::format("run{}", n);
        auto r = run_davn({"traffic", "--density", "25", "--seed", "5", "--duration", "60", "-o", run.string()});
        INFO(r.err);
        REQUIRE(r.status == 0);
        r = run_davn({"ingest", run.string(), "-o", (dir / fmt::format("t{}.h5", n)).string()});
        REQUIRE(r.status == 0);
        r = run_davn({"replay", (dir / fmt::format("t{}.h5", n)).string(), "-o",
                      (dir / fmt::format("d{}.h5", n)).string()});
        REQUIRE(r.status == 0);
        // SUMO dates its FCD header to the second (under a frozen clock, which this shows).
        std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    }
    // The FCD is the same bytes; the manifests differ (each records its own
    // command line, with its run folder), and the traces say so in their provenance...
    const auto fcd1 = root_attr(dir / "t1.h5", "fcd_sha256"), fcd2 = root_attr(dir / "t2.h5", "fcd_sha256");
    CHECK(fcd1.size() == 64);
    CHECK(fcd1 == fcd2);
    CHECK(root_attr(dir / "t1.h5", "provenance_sha256") != root_attr(dir / "t2.h5", "provenance_sha256"));
    // ...but their content, and so every dataset replayed from them, is the same.
    const auto trace = validated_hash(dir / "t1.h5");
    CHECK(validated_hash(dir / "t2.h5") == trace);
    CHECK(root_attr(dir / "d1.h5", "trace_content_hash") == trace);
    CHECK(validated_hash(dir / "d1.h5") == validated_hash(dir / "d2.h5"));
}

TEST_CASE("ingest writes the same trace bytes whatever the number of parse threads", "[pipeline][identity][threads]") {
    // ring-small's XML spans a few chunks, so two workers parse it in turns.
    TempDir dir("davn-identity-threads");
    const auto gz = davn::test::source_dir() / "data/fixtures/ring-small/fcd.xml.gz";
    davn::test::write_file(dir / "fcd.xml", davn::test::gunzip(davn::test::read_file(gz)));
    for (const auto& fcd : {gz, dir / "fcd.xml"}) {
        std::vector<std::string> traces;
        for (const char* threads : {"1", "2"}) {
            const auto out = dir / fmt::format("t{}.h5", threads);
            const auto r = run_davn({"ingest", fcd.string(), "-o", out.string(), "--force", "--threads", threads});
            INFO(r.err);
            REQUIRE(r.status == 0);
            traces.push_back(davn::test::read_file(out));
            // A second apart: equal bytes are no accident of the same clock second.
            std::this_thread::sleep_for(std::chrono::milliseconds(1100));
        }
        INFO(fcd.filename().string());
        CHECK(traces[0] == traces[1]);
    }
}
