// SPDX-License-Identifier: MIT
#pragma once

// Child processes: the one place that forks. Used by the traffic stage
// (netconvert, SUMO), sweeps (davn jobs) and the isolated readers of
// validate and inspect (a forked function).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <sys/types.h>
#include <utility>
#include <vector>

namespace davn {

// How a child ended.
struct ExitStatus {
    int code = -1;   // exit code when it exited, else -1
    int signal = 0;  // the signal that ended it, else 0

    bool ok() const noexcept { return signal == 0 && code == 0; }
    // As a shell reports it: the code, or 128 + the signal.
    int shell_code() const noexcept { return signal != 0 ? 128 + signal : code; }
    // "exit status 3", "signal 9 (SIGKILL)".
    std::string text() const;
};

struct Command {
    std::filesystem::path program;  // a path: find_program() looks names up
    std::vector<std::string> args;  // without the program
    std::filesystem::path cwd;      // empty: the current folder
    // Set in the child; nullopt unsets the variable.
    std::vector<std::pair<std::string, std::optional<std::string>>> env;
    // Where stdout and stderr go: a file each (the same path: one file for
    // both), or, with pipe_output, both into a pipe read with read_lines().
    // Otherwise they are inherited. stdin is always /dev/null.
    std::filesystem::path stdout_file, stderr_file;
    bool pipe_output = false;
    // (Every child also gets PR_SET_PDEATHSIG: it is killed when the thread
    // that started it ends, so start processes from the main thread.)
    // Its own process group, so a Ctrl-C on the terminal reaches davn alone
    // (which passes it on once: SUMO takes a second one as "stop now").
    bool own_process_group = false;
};

class Process {
public:
    // Starts `command`; davn::Error when it cannot (a program that cannot be
    // executed ends with exit code 127 and a line on its stderr).
    static Process start(const Command& command);
    // Runs `body` in a forked copy of this process; what it returns is the
    // child's exit code. stdout and stderr are flushed before and after.
    static Process fork(const std::function<int()>& body);

    Process(Process&& other) noexcept;
    Process& operator=(Process&& other) noexcept;
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;
    ~Process();  // waits for a child not waited for, without throwing

    pid_t pid() const noexcept { return m_pid; }

    // With pipe_output: calls on_line for each line until the child closes
    // its output. Lines end at '\n' or '\r' (SUMO's progress lines).
    void read_lines(const std::function<void(std::string_view)>& on_line);

    ExitStatus wait();

    // Waits for the first of `children` to end; returns its index, with its
    // status in `status`. Every child must not have been waited for.
    static std::size_t wait_any(std::span<Process* const> children, ExitStatus& status);

private:
    Process() = default;
    void finish() noexcept;  // closes the pipe and reaps the child
    pid_t m_pid = -1;
    int m_fd = -1;
    bool m_waited = false;
};

// Runs `body` in a forked copy of this process and hands back the text it
// returns. nullopt when the child ended without returning it (it crashed, a
// sanitizer or a library stopped it): `status` says how it ended. For work
// on input that may crash a library, such as a damaged HDF5 file.
std::optional<std::string> run_forked(const std::function<std::string()>& body, ExitStatus& status);

// Runs `command` to its end with its output captured (pipe_output).
struct Captured {
    ExitStatus status;
    std::string output;  // stdout and stderr, lines joined with '\n', empty lines dropped
};
Captured capture(Command command);

// While alive, SIGINT, SIGTERM and SIGHUP sent to davn are passed on to
// `child`, so a scheduler's time-out still ends in a recorded result.
class SignalForward {
public:
    explicit SignalForward(const Process& child);
    ~SignalForward();
    SignalForward(const SignalForward&) = delete;
    SignalForward& operator=(const SignalForward&) = delete;

    int received() const noexcept;  // the last signal passed on, 0 when none
    // Once the child is reaped: signals are still recorded, and passed on to no one.
    void child_ended() noexcept;
};

// A job of a graph of commands: it runs once every job it depends on ended
// well.
struct GraphJob {
    Command command;
    std::vector<std::size_t> depends;  // indices of earlier jobs
    bool done = false;                 // already done: not run, counts as ended well
};
enum class JobState { pending, running, ok, failed, skipped };

// Runs the jobs not done, up to `parallel` at once, in index order as they
// become ready; a job whose dependency failed or was skipped is skipped.
// `ended(i, status)` is called as each run ends and says whether it ended
// well (e.g. status.ok() and its output present). Returns every job's state.
std::vector<JobState> run_graph(std::span<const GraphJob> jobs, unsigned parallel,
                                const std::function<bool(std::size_t, const ExitStatus&)>& ended);

// The program named by environment variable `override_env` (a path, or a
// name looked up on PATH) when it is set, else `name` on PATH; empty when
// there is none.
std::filesystem::path find_program(std::string_view name, const char* override_env = nullptr);

// This davn's own executable (/proc/self/exe, symlinks resolved): what
// sweeps and verify run their jobs with; davn::Error when unreadable.
std::filesystem::path this_program();

} // namespace davn
