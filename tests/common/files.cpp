// SPDX-License-Identifier: MIT
#include "common/files.hpp"
#include "common/error.hpp"
#include "common/process.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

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

namespace {

// The exit status of what `f` throws (0: nothing).
template <class F>
int status_of(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return davn::exit_code_for(e);
    }
    return 0;
}

} // namespace

TEST_CASE("atomic output refuses an existing target unless forced", "[common][atomic]") {
    davn::test::TempDir dir;
    const auto target = dir / "out";
    davn::test::write_file(target, "old");
    // About a file that is there: exit 1, as every file's error (README).
    CHECK_THROWS_WITH(AtomicOutput(target, false), "'" + target.string() + "' exists; use --force to replace it");
    CHECK(status_of([&] { AtomicOutput(target, false); }) == 1);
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
    CHECK(status_of([&] { AtomicOutput(target, false, AtomicOutput::Kind::directory); }) == 1);
    // A file target is never taken for a folder.
    davn::test::write_file(dir / "f", "");
    CHECK(status_of([&] { AtomicOutput(dir / "f", false, AtomicOutput::Kind::directory); }) == 1);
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

TEST_CASE("a temporary of a writer that ended but is not reaped yet is stale", "[common][atomic]") {
    // A job killed with its sweep stays a zombie until init reaps it; it
    // answers kill(pid, 0), but writes nothing any more.
    davn::Command c;
    c.program = davn::find_program("sh");
    c.args = {"-c", "exit 0"};
    auto child = davn::Process::start(c);
    const auto pid = static_cast<long>(child.pid());
    const auto state = [&] {
        std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
        std::string stat;
        std::getline(in, stat);
        const auto close = stat.rfind(')');
        return close == std::string::npos || close + 2 >= stat.size() ? '?' : stat[close + 2];
    };
    for (int i = 0; i < 500 && state() != 'Z'; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    REQUIRE(state() == 'Z');  // ended, not yet waited for
    davn::test::TempDir dir;
    const auto name = ".out.h5.tmp-" + davn::host_name() + "-" + std::to_string(pid) + "-0000abcd";
    davn::test::write_file(dir / name, "");
    const auto found = davn::temporaries_in(dir.path(), std::chrono::hours(6));
    REQUIRE(found.size() == 1);
    CHECK_FALSE(found[0].alive);
    CHECK(found[0].why_stale == "process " + std::to_string(pid) + " on " + davn::host_name() + " is gone");
    CHECK(child.wait().ok());
}
