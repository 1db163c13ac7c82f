// SPDX-License-Identifier: MIT
#include "common/process.hpp"

#include "common/error.hpp"
#include "common/files.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <fcntl.h>
#include <sys/wait.h>
#include <sys/prctl.h>
#include <unistd.h>

namespace davn {

namespace fs = std::filesystem;

namespace {

ExitStatus decode(int wstatus) {
    ExitStatus s;
    if (WIFEXITED(wstatus)) {
        s.code = WEXITSTATUS(wstatus);
    } else if (WIFSIGNALED(wstatus)) {
        s.signal = WTERMSIG(wstatus);
    }
    return s;
}

// In the child, between fork and exec: only async-signal-safe calls, then
// _exit on any failure.
[[noreturn]] void child_fail(const char* what, const char* name) {
    std::fprintf(stderr, "cannot %s %s: %s\n", what, name, std::strerror(errno));
    ::_exit(127);
}

int open_output(const fs::path& p) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        child_fail("open", p.c_str());
    }
    return fd;
}

} // namespace

std::string ExitStatus::text() const {
    if (signal != 0) {
        const char* abbrev = ::sigabbrev_np(signal);
        return fmt::format("signal {} (SIG{})", signal, abbrev != nullptr ? abbrev : "?");
    }
    return fmt::format("exit status {}", code);
}

Process Process::start(const Command& c) {
    int fds[2] = {-1, -1};
    if (c.pipe_output && ::pipe2(fds, O_CLOEXEC) != 0) {
        throw Error(fmt::format("cannot start '{}': {}", c.program.string(), std::strerror(errno)));
    }
    // Everything the child needs, prepared before fork (no allocation after it).
    std::vector<std::string> words{c.program.string()};
    words.insert(words.end(), c.args.begin(), c.args.end());
    std::vector<char*> argv;
    for (auto& w : words) {
        argv.push_back(w.data());
    }
    argv.push_back(nullptr);
    // The child's environment: ours with c.env applied (a later entry for a
    // name wins), for execve: setenv after fork may allocate, and another
    // thread may hold the allocator's lock at the fork.
    std::vector<std::string> env_words;
    auto overridden = [&](std::string_view name) {
        return std::any_of(c.env.begin(), c.env.end(), [&](const auto& v) { return v.first == name; });
    };
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string_view word(*e);
        if (!overridden(word.substr(0, word.find('=')))) env_words.emplace_back(word);
    }
    for (auto it = c.env.begin(); it != c.env.end(); ++it) {
        const bool last = std::none_of(std::next(it), c.env.end(), [&](const auto& v) { return v.first == it->first; });
        if (last && it->second) env_words.push_back(it->first + "=" + *it->second);
    }
    std::vector<char*> envp;
    for (auto& w : env_words) envp.push_back(w.data());
    envp.push_back(nullptr);

    std::fflush(stdout);
    std::fflush(stderr);
    Process p;
    const pid_t parent = ::getpid();
    p.m_pid = ::fork();
    if (p.m_pid < 0) {
        if (c.pipe_output) {
            ::close(fds[0]);
            ::close(fds[1]);
        }
        throw Error(fmt::format("cannot start '{}': {}", c.program.string(), std::strerror(errno)));
    }
    if (p.m_pid == 0) {
        if (c.own_process_group) {
            ::setpgid(0, 0);
        }
        // A davn killed outright (SIGKILL, a cluster's time limit) takes its
        // children along, instead of leaving a SUMO writing for an hour into
        // a temporary nobody will commit.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) {
            ::_exit(127);  // the parent died before prctl took effect
        }
        ::signal(SIGXFSZ, SIG_DFL);  // davn ignores it (cli/main.cpp); exec keeps an ignored signal ignored
        const int devnull = ::open("/dev/null", O_RDONLY);
        if (devnull >= 0) {
            ::dup2(devnull, 0);
        }
        if (c.pipe_output) {
            ::dup2(fds[1], 1);
            ::dup2(fds[1], 2);
        } else {
            if (!c.stdout_file.empty()) {
                ::dup2(open_output(c.stdout_file), 1);
            }
            if (!c.stderr_file.empty()) {
                if (c.stderr_file == c.stdout_file) {
                    ::dup2(1, 2);
                } else {
                    ::dup2(open_output(c.stderr_file), 2);
                }
            }
        }
        if (!c.cwd.empty() && ::chdir(c.cwd.c_str()) != 0) {
            child_fail("enter", c.cwd.c_str());
        }
        ::execve(argv[0], argv.data(), envp.data());
        child_fail("run", argv[0]);
    }
    if (c.pipe_output) {
        ::close(fds[1]);
        p.m_fd = fds[0];
    }
    return p;
}

Process Process::fork(const std::function<int()>& body) {
    std::fflush(stdout);
    std::fflush(stderr);
    Process p;
    p.m_pid = ::fork();
    if (p.m_pid < 0) {
        throw Error(fmt::format("cannot start a child process: {}", std::strerror(errno)));
    }
    if (p.m_pid == 0) {
        int code = 1;
        try {
            code = body();
        } catch (...) {
            code = 1;  // the body reports its own errors; nothing may escape the fork
        }
        std::fflush(stdout);
        std::fflush(stderr);
        ::_exit(code);
    }
    return p;
}

Process::Process(Process&& o) noexcept : m_pid(o.m_pid), m_fd(o.m_fd), m_waited(o.m_waited) {
    o.m_pid = -1;
    o.m_fd = -1;
}

Process& Process::operator=(Process&& o) noexcept {
    if (this != &o) {
        finish();
        m_pid = std::exchange(o.m_pid, -1);
        m_fd = std::exchange(o.m_fd, -1);
        m_waited = o.m_waited;
    }
    return *this;
}

Process::~Process() { finish(); }

void Process::finish() noexcept {
    if (m_fd >= 0) {
        ::close(m_fd);
        m_fd = -1;
    }
    if (m_pid > 0 && !m_waited) {
        int st = 0;
        while (::waitpid(m_pid, &st, 0) < 0 && errno == EINTR) {
        }
        m_waited = true;
    }
}

void Process::read_lines(const std::function<void(std::string_view)>& on_line) {
    if (m_fd < 0) {
        return;
    }
    std::string pending;
    char buf[8192];
    for (;;) {
        const ssize_t n = ::read(m_fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            break;
        }
        for (ssize_t i = 0; i < n; ++i) {
            const char ch = buf[i];
            if (ch == '\n' || ch == '\r') {
                on_line(pending);
                pending.clear();
            } else {
                pending.push_back(ch);
            }
        }
    }
    if (!pending.empty()) {
        on_line(pending);
    }
    ::close(m_fd);
    m_fd = -1;
}

ExitStatus Process::wait() {
    int st = 0;
    while (::waitpid(m_pid, &st, 0) < 0) {
        if (errno != EINTR) {
            m_waited = true;
            throw Error(fmt::format("cannot wait for process {}: {}", m_pid, std::strerror(errno)));
        }
    }
    m_waited = true;
    return decode(st);
}

std::size_t Process::wait_any(std::span<Process* const> children, ExitStatus& status) {
    for (;;) {
        int st = 0;
        const pid_t pid = ::waitpid(-1, &st, 0);
        if (pid < 0) {
            if (errno == EINTR) {
                continue;
            }
            throw Error(fmt::format("cannot wait for child processes: {}", std::strerror(errno)));
        }
        for (std::size_t i = 0; i < children.size(); ++i) {
            if (children[i]->m_pid == pid) {
                children[i]->m_waited = true;
                status = decode(st);
                return i;
            }
        }
        // Some other child of ours (already given up on): keep waiting.
    }
}

std::optional<std::string> run_forked(const std::function<std::string()>& body, ExitStatus& status) {
    int fds[2] = {-1, -1};
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        throw Error(fmt::format("cannot start a child process: {}", std::strerror(errno)));
    }
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw Error(fmt::format("cannot start a child process: {}", std::strerror(errno)));
    }
    if (pid == 0) {
        ::close(fds[0]);
        // The child shares the parent's lock descriptors (no exec closes
        // them): it gives them up, and dies with its parent, so that a killed
        // writer's locks go with it.
        close_held_locks();
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        // A leading mark tells a returned text from a child that died mid-way.
        std::string text(1, 'R');
        try {
            text += body();
        } catch (...) {
            ::_exit(1);  // the body handles its own errors: this is a failure to return
        }
        std::fflush(stdout);
        std::fflush(stderr);
        for (std::size_t done = 0; done < text.size();) {
            const auto n = ::write(fds[1], text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) ::_exit(1);
            done += static_cast<std::size_t>(n);
        }
        ::_exit(0);  // no exit handlers: the library state may be damaged
    }
    ::close(fds[1]);
    std::string got;
    char buf[4096];
    for (;;) {
        const auto n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        got.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    int st = 0;
    while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    status = decode(st);
    if (!status.ok() || got.empty() || got.front() != 'R') {
        return std::nullopt;
    }
    return got.substr(1);
}

Captured capture(Command command) {
    command.pipe_output = true;
    auto p = Process::start(command);
    Captured out;
    p.read_lines([&](std::string_view line) {
        if (!line.empty()) {
            out.output.append(line);
            out.output.push_back('\n');
        }
    });
    out.status = p.wait();
    return out;
}

// --- signal forwarding --------------------------------------------------------

namespace {

volatile std::sig_atomic_t g_forward_pid = 0;
volatile std::sig_atomic_t g_received = 0;
constexpr int forwarded_signals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[std::size(forwarded_signals)];

extern "C" void forward_signal(int sig) {
    g_received = sig;
    if (g_forward_pid > 0) {
        ::kill(static_cast<pid_t>(g_forward_pid), sig);
    }
}

} // namespace

SignalForward::SignalForward(const Process& child) {
    g_received = 0;
    g_forward_pid = child.pid();
    struct sigaction sa {};
    sa.sa_handler = forward_signal;
    sigemptyset(&sa.sa_mask);
    for (std::size_t i = 0; i < std::size(forwarded_signals); ++i) {
        ::sigaction(forwarded_signals[i], &sa, &g_previous[i]);
    }
}

SignalForward::~SignalForward() {
    for (std::size_t i = 0; i < std::size(forwarded_signals); ++i) {
        ::sigaction(forwarded_signals[i], &g_previous[i], nullptr);
    }
    g_forward_pid = 0;
}

int SignalForward::received() const noexcept { return g_received; }

void SignalForward::child_ended() noexcept { g_forward_pid = 0; }

// --- programs -----------------------------------------------------------------

fs::path find_program(std::string_view name, const char* override_env) {
    const char* given = override_env != nullptr ? std::getenv(override_env) : nullptr;
    const std::string want = given != nullptr && *given != '\0' ? given : std::string(name);
    if (want.find('/') != std::string::npos) {
        return ::access(want.c_str(), X_OK) == 0 ? fs::absolute(want) : fs::path();
    }
    const char* path = std::getenv("PATH");
    std::string_view rest = path != nullptr ? path : "/usr/bin:/bin";
    for (;;) {
        const auto colon = rest.find(':');
        const auto dir = rest.substr(0, colon);
        const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / want;
        std::error_code ec;
        if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate, ec)) {
            return fs::absolute(candidate);
        }
        if (colon == std::string_view::npos) {
            return {};
        }
        rest.remove_prefix(colon + 1);
    }
}

std::vector<JobState> run_graph(std::span<const GraphJob> jobs, unsigned parallel,
                                const std::function<bool(std::size_t, const ExitStatus&)>& ended) {
    std::vector<JobState> state(jobs.size(), JobState::pending);
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        if (jobs[i].done) state[i] = JobState::ok;
    }
    std::vector<Process> running;
    std::vector<std::size_t> running_job;
    parallel = std::max(parallel, 1u);
    while (true) {
        // Start every job whose inputs are ready, up to the limit; skip those whose inputs failed.
        for (std::size_t i = 0; i < jobs.size() && running.size() < parallel; ++i) {
            if (state[i] != JobState::pending) continue;
            bool ready = true, blocked = false;
            for (const auto d : jobs[i].depends) {
                ready = ready && state[d] == JobState::ok;
                blocked = blocked || state[d] == JobState::failed || state[d] == JobState::skipped;
            }
            if (blocked) {
                state[i] = JobState::skipped;
                continue;
            }
            if (ready) {
                running.push_back(Process::start(jobs[i].command));
                running_job.push_back(i);
                state[i] = JobState::running;
            }
        }
        if (running.empty()) break;
        std::vector<Process*> children;
        for (auto& p : running) children.push_back(&p);
        ExitStatus status;
        const auto which = Process::wait_any(children, status);
        const auto i = running_job[which];
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(which));
        running_job.erase(running_job.begin() + static_cast<std::ptrdiff_t>(which));
        state[i] = ended(i, status) ? JobState::ok : JobState::failed;
    }
    return state;
}

fs::path this_program() {
    std::error_code ec;
    auto exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw Error(fmt::format("cannot read /proc/self/exe: {}", ec.message()));
    return exe;
}

} // namespace davn
