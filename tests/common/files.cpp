// SPDX-License-Identifier: MIT
#include "common/files.hpp"
#include "common/error.hpp"
#include "common/process.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include <csignal>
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

namespace {

// A child process that holds the lock of `target` until it is killed; returns its PID once it holds it.
pid_t lock_holder(const fs::path& target) {
    int ready[2];
    REQUIRE(::pipe(ready) == 0);
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        davn::OutputLock lock(target);
        (void)!::write(ready[1], "1", 1);
        for (;;) ::pause();
    }
    ::close(ready[1]);
    char c = 0;
    REQUIRE(::read(ready[0], &c, 1) == 1);
    ::close(ready[0]);
    return pid;
}

void kill_and_reap(pid_t pid) {
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
}

} // namespace

TEST_CASE("a temporary is alive while its writer holds the output's lock, whatever its PID", "[common][atomic][lock]") {
    davn::test::TempDir dir;
    const auto target = dir / "out.h5";
    const auto holder = lock_holder(target);
    // Its name may carry any PID: a live one of another program (this test's), as after PID reuse.
    const auto name = ".out.h5.tmp-" + davn::host_name() + "-" + std::to_string(::getpid()) + "-0000abcd";
    davn::test::write_file(dir / name, "");
    auto found = davn::temporaries_in(dir.path(), std::chrono::hours(6));
    REQUIRE(found.size() == 1);
    CHECK(found[0].alive);
    CHECK(davn::OutputLock::held(target));
    // Killed: the kernel releases the lock, and the temporary is stale though its PID runs.
    kill_and_reap(holder);
    found = davn::temporaries_in(dir.path(), std::chrono::hours(6));
    REQUIRE(found.size() == 1);
    CHECK_FALSE(found[0].alive);
    CHECK(found[0].why_stale == "its writer, process " + std::to_string(::getpid()) + " on " + davn::host_name() +
                                    ", holds no lock on it: it is gone");
    CHECK_FALSE(fs::exists(dir / ".out.h5.lock"));  // the killed writer's lock file, removed by the look

    // A lock file a writer killed after its commit left, with no temporary: removed, the output named.
    const auto committed = lock_holder(dir / "done.h5");
    kill_and_reap(committed);
    REQUIRE(fs::exists(dir / ".done.h5.lock"));
    CHECK(davn::remove_stale_locks(dir.path()) == std::vector<fs::path>{dir / "done.h5"});
    CHECK_FALSE(fs::exists(dir / ".done.h5.lock"));
}

TEST_CASE("an output's lock: a second writer waits for the first, which may be killed", "[common][atomic][lock]") {
    davn::test::TempDir dir;
    const auto target = dir / "run";
    const auto holder = lock_holder(target);
    std::atomic<bool> waiting{false}, got{false};
    std::thread second([&] {
        davn::OutputLock lock(target, [&] { waiting = true; });
        got = true;
    });
    for (int i = 0; i < 500 && !waiting; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    CHECK(waiting);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    CHECK_FALSE(got);  // still the first writer's
    kill_and_reap(holder);
    second.join();
    CHECK(got);
    // Released on destruction, its file removed; a process may take its own lock again.
    CHECK_FALSE(davn::OutputLock::held(target));
    CHECK_FALSE(fs::exists(dir / ".run.lock"));
    {
        // Spelt another way, the same output: the process finds the lock it holds.
        davn::OutputLock a(target), b(dir / "." / "run" / "");
        CHECK(davn::OutputLock::held(target));
        CHECK(fs::exists(dir / ".run.lock"));
    }
    CHECK_FALSE(fs::exists(dir / ".run.lock"));
}

TEST_CASE("an atomic output holds its target's lock until it is committed", "[common][atomic][lock]") {
    davn::test::TempDir dir;
    {
        AtomicOutput out(dir / "x.txt", false);
        CHECK(davn::OutputLock::held(dir / "x.txt"));
        davn::test::write_file(out.temp_path(), "x");
        out.commit();
    }
    CHECK_FALSE(davn::OutputLock::held(dir / "x.txt"));
    CHECK(davn::test::read_file(dir / "x.txt") == "x");
    CHECK_FALSE(fs::exists(dir / ".x.txt.lock"));
}
