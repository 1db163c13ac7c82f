// SPDX-License-Identifier: MIT
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/process.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <csignal>
#include <vector>

using davn::Command;
using davn::Process;

namespace {

Command shell(const std::string& script) {
    Command c;
    c.program = davn::find_program("sh");
    c.args = {"-c", script};
    return c;
}

} // namespace

TEST_CASE("a child's output comes back line by line, a carriage return ending a line too", "[common][process]") {
    auto c = shell("printf 'one\\ntwo\\rthree\\n'; echo err >&2");
    c.pipe_output = true;
    auto p = Process::start(c);
    std::vector<std::string> lines;
    p.read_lines([&](std::string_view l) { lines.emplace_back(l); });
    CHECK(p.wait().ok());
    CHECK(lines == std::vector<std::string>{"one", "two", "three", "err"});
}

TEST_CASE("exit codes and signals are told apart", "[common][process]") {
    const auto code = Process::start(shell("exit 3")).wait();
    CHECK(code.code == 3);
    CHECK(code.signal == 0);
    CHECK(code.shell_code() == 3);
    CHECK(code.text() == "exit status 3");
    const auto killed = Process::start(shell("kill -9 $$")).wait();
    CHECK(killed.signal == SIGKILL);
    CHECK(killed.shell_code() == 137);
    CHECK(killed.text() == "signal 9 (SIGKILL)");
    CHECK_FALSE(killed.ok());
}

TEST_CASE("a program that cannot run ends with 127 and says why", "[common][process]") {
    Command c;
    c.program = "/nonexistent/program";
    const auto r = davn::capture(c);
    CHECK(r.status.code == 127);
    CHECK(r.output.find("cannot run /nonexistent/program") != std::string::npos);
}

TEST_CASE("environment, folder and output files reach the child", "[common][process]") {
    davn::test::TempDir dir;
    ::setenv("DAVN_TEST_UNSET_ME", "x", 1);
    ::setenv("DAVN_TEST_KEPT", "kept", 1);
    auto c = shell("pwd; echo \"$DAVN_TEST_SET\" \"${DAVN_TEST_UNSET_ME-unset}\" \"$DAVN_TEST_KEPT\"; echo to-err >&2");
    c.cwd = dir.path();
    // The later of two entries for a name wins.
    c.env = {{"DAVN_TEST_SET", "first"}, {"DAVN_TEST_UNSET_ME", std::nullopt}, {"DAVN_TEST_SET", "set"}};
    c.stdout_file = dir / "out.txt";
    c.stderr_file = dir / "err.txt";
    CHECK(Process::start(c).wait().ok());
    CHECK(davn::read_file(dir / "out.txt") == std::filesystem::canonical(dir.path()).string() + "\nset unset kept\n");
    CHECK(davn::read_file(dir / "err.txt") == "to-err\n");

    SECTION("one file for both streams keeps their order") {
        c.stderr_file = c.stdout_file;
        CHECK(Process::start(c).wait().ok());
        CHECK(davn::read_file(dir / "out.txt").ends_with("set unset kept\nto-err\n"));
    }
}

TEST_CASE("a forked function's return value is the child's exit code", "[common][process]") {
    CHECK(Process::fork([] { return 5; }).wait().code == 5);
    CHECK(Process::fork([]() -> int { throw std::runtime_error("no"); }).wait().code == 1);
    // (The test framework's own handler is inherited by the fork: restore the default.)
    CHECK(Process::fork([]() -> int {
              std::signal(SIGABRT, SIG_DFL);
              std::raise(SIGABRT);
              return 0;
          }).wait().signal == SIGABRT);
}

TEST_CASE("wait_any returns the child that ended first", "[common][process]") {
    auto slow = Process::start(shell("sleep 2"));
    auto fast = Process::start(shell("exit 4"));
    std::vector<Process*> running{&slow, &fast};
    davn::ExitStatus st;
    CHECK(Process::wait_any(running, st) == 1);
    CHECK(st.code == 4);
    ::kill(slow.pid(), SIGKILL);
    running = {&slow};
    CHECK(Process::wait_any(running, st) == 0);
    CHECK(st.signal == SIGKILL);
}

TEST_CASE("signals sent to davn are passed on to the child", "[common][process]") {
    auto c = shell("trap 'echo got TERM; exit 7' TERM; echo ready; while :; do sleep 0.05; done");
    c.pipe_output = true;
    c.own_process_group = true;
    auto p = Process::start(c);
    davn::SignalForward forward(p);
    std::vector<std::string> lines;
    p.read_lines([&](std::string_view l) {
        lines.emplace_back(l);
        if (l == "ready") ::kill(::getpid(), SIGTERM);  // to ourselves: the handler forwards it
    });
    CHECK(p.wait().code == 7);
    CHECK(forward.received() == SIGTERM);
    CHECK(lines == std::vector<std::string>{"ready", "got TERM"});
}

TEST_CASE("once the child has ended, signals are recorded and passed on to no one", "[common][process]") {
    auto p = Process::start(shell("exit 0"));
    davn::SignalForward forward(p);
    CHECK(p.wait().ok());
    forward.child_ended();
    CHECK(forward.received() == 0);
    ::kill(::getpid(), SIGTERM);  // would end this test program without the handler
    CHECK(forward.received() == SIGTERM);
}

TEST_CASE("programs are found on PATH or through an override variable", "[common][process]") {
    CHECK(davn::find_program("sh").filename() == "sh");
    CHECK(davn::find_program("davn-no-such-program").empty());
    ::setenv("DAVN_TEST_PROGRAM", "/bin/true", 1);
    CHECK(davn::find_program("sh", "DAVN_TEST_PROGRAM") == "/bin/true");
    ::setenv("DAVN_TEST_PROGRAM", "/nonexistent/x", 1);
    CHECK(davn::find_program("sh", "DAVN_TEST_PROGRAM").empty());
    ::unsetenv("DAVN_TEST_PROGRAM");
}

TEST_CASE("run_forked hands back what the child returns, or says how it died", "[common][process]") {
    davn::ExitStatus st;
    CHECK(davn::run_forked([] { return std::string("done\nwith lines"); }, st) == "done\nwith lines");
    CHECK(st.ok());
    CHECK(davn::run_forked([] { return std::string(); }, st) == "");
    // A crash, a library's exit() and an escaping exception all return nothing.
    CHECK_FALSE(davn::run_forked(
                    []() -> std::string {
                        std::signal(SIGSEGV, SIG_DFL);  // not the test framework's handler
                        std::raise(SIGSEGV);
                        return "never";
                    },
                    st)
                    .has_value());
    CHECK(st.signal == SIGSEGV);
    CHECK_FALSE(davn::run_forked([]() -> std::string { std::exit(1); }, st).has_value());
    CHECK(st.code == 1);
    CHECK_FALSE(davn::run_forked([]() -> std::string { throw std::runtime_error("x"); }, st).has_value());
}

TEST_CASE("run_graph runs each job after its dependencies and skips what depends on a failure",
          "[common][process]") {
    davn::test::TempDir dir;
    const auto log = (dir / "order").string();
    auto job = [&](const std::string& name, int code, std::vector<std::size_t> depends) {
        davn::GraphJob j;
        j.command = shell(fmt::format("sleep 0.05; echo {} >> '{}'; exit {}", name, log, code));
        j.depends = std::move(depends);
        return j;
    };
    // 0 -> 2, 1 fails -> 3 skipped -> 4 skipped; 5 already done -> 6.
    std::vector<davn::GraphJob> jobs{job("a", 0, {}), job("b", 1, {}), job("c", 0, {0}),
                                     job("d", 0, {1}), job("e", 0, {3}), job("f", 0, {}),
                                     job("g", 0, {5})};
    jobs[5].done = true;
    std::vector<std::size_t> ended;
    const auto states = davn::run_graph(jobs, 2, [&](std::size_t i, const davn::ExitStatus& s) {
        ended.push_back(i);
        return s.ok();
    });
    using S = davn::JobState;
    CHECK(states == std::vector<S>{S::ok, S::failed, S::ok, S::skipped, S::skipped, S::ok, S::ok});
    // Run: a, b, c, g (f was done); c after a.
    const auto order = davn::test::read_file(log);
    CHECK(order.size() == 8);
    CHECK(order.find('c') > order.find('a'));
    CHECK(order.find('d') == std::string::npos);
    CHECK(order.find('f') == std::string::npos);
    CHECK(ended.size() == 4);
}
