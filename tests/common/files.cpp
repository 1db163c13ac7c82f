// SPDX-License-Identifier: MIT
#include "common/files.hpp"
#include "common/error.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using davn::AtomicOutput;

TEST_CASE("atomic output appears only on commit", "[common][atomic]") {
    davn::test::TempDir dir;
    const auto target = dir / "out.h5";
    {
        AtomicOutput out(target, false);
        davn::test::write_file(out.temp_path(), "partial");
        CHECK(out.temp_path().parent_path() == dir.path());
        CHECK_FALSE(fs::exists(target));
    }  // no commit: the temporary is removed
    CHECK_FALSE(fs::exists(target));
    CHECK(fs::is_empty(dir.path()));

    AtomicOutput out(target, false);
    davn::test::write_file(out.temp_path(), "complete");
    out.commit();
    CHECK(davn::test::read_file(target) == "complete");
}

TEST_CASE("atomic output refuses an existing target unless forced", "[common][atomic]") {
    davn::test::TempDir dir;
    const auto target = dir / "out";
    davn::test::write_file(target, "old");
    CHECK_THROWS_AS(AtomicOutput(target, false), davn::UsageError);
    {
        AtomicOutput out(target, true);
        davn::test::write_file(out.temp_path(), "new");
        CHECK(davn::test::read_file(target) == "old");  // untouched until commit
        out.commit();
    }
    CHECK(davn::test::read_file(target) == "new");
}

TEST_CASE("atomic folder output replaces an empty folder, never a full one", "[common][atomic]") {
    davn::test::TempDir dir;
    const auto target = dir / "run";
    fs::create_directory(target);  // as Snakemake makes the folder of a job's output
    {
        AtomicOutput out(target, false, AtomicOutput::Kind::directory);
        davn::test::write_file(out.temp_path() / "manifest.json", "{}");
        out.commit();
    }
    CHECK(davn::test::read_file(target / "manifest.json") == "{}");
    CHECK_THROWS_AS(AtomicOutput(target, false, AtomicOutput::Kind::directory), davn::UsageError);
    // A file target is never taken for a folder.
    davn::test::write_file(dir / "f", "");
    CHECK_THROWS_AS(AtomicOutput(dir / "f", false, AtomicOutput::Kind::directory), davn::UsageError);
}

TEST_CASE("atomic folder output can be kept under a diagnosis name", "[common][atomic]") {
    davn::test::TempDir dir;
    const auto target = dir / "run";
    AtomicOutput out(target, false, AtomicOutput::Kind::directory);
    REQUIRE(fs::is_directory(out.temp_path()));
    davn::test::write_file(out.temp_path() / "log", "x");
    out.keep_as(dir / "run.failed");
    CHECK_FALSE(fs::exists(target));
    CHECK(davn::test::read_file(dir / "run.failed" / "log") == "x");
}

TEST_CASE("atomic output into a missing folder is an error naming it", "[common][atomic]") {
    CHECK_THROWS_WITH(AtomicOutput("/nonexistent/dir/out.h5", false),
                      "cannot write '/nonexistent/dir/out.h5': folder '/nonexistent/dir' does not exist");
}

TEST_CASE("a temporary of a writer that ended is stale, even while the writer is a zombie", "[common][atomic]") {
    davn::test::TempDir dir;
    // A child that ends at once and is not reaped yet: a zombie, as a killed
    // writer is when PID 1 reaps no orphans.
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) ::_exit(0);
    for (int i = 0; i < 200; ++i) {  // until the kernel has it as ended
        std::ifstream stat(fmt::format("/proc/{}/stat", child));
        std::string line;
        std::getline(stat, line);
        if (line.find(") Z") != std::string::npos) break;
        ::usleep(10'000);
    }
    const auto ended = dir / fmt::format(".run.tmp-{}-{}-def", davn::host_name(), child);
    davn::test::write_file(ended, "");
    const auto found = davn::temporaries_in(dir.path(), std::chrono::hours(6));
    ::waitpid(child, nullptr, 0);
    REQUIRE(found.size() == 1);
    CHECK(found[0].pid == child);
    CHECK_FALSE(found[0].alive);
    CHECK(found[0].why_stale == fmt::format("process {} on {} is gone", child, davn::host_name()));
}
