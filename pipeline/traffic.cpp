// SPDX-License-Identifier: MIT
#include "pipeline/traffic.hpp"

#include "common/files.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "ingest/fcd_check.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#ifndef DAVN_SOURCE_SCENARIO_DIR
#define DAVN_SOURCE_SCENARIO_DIR "data/scenarios/ring"
#endif

extern char** environ;

namespace davn::pipeline {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The scenario's input files, copied into RUN_DIR/scenario/.
constexpr const char* scenario_files[] = {"ring.nod.xml", "ring.edg.xml", "vtypes.add.xml"};

// The ring's edges in driving order (ring.edg.xml) and its lanes.
constexpr const char* ring_edge_ids[] = {"north", "south"};
constexpr int ring_lanes = 3;

// The band the front bumpers must stay in: the carriageway's middle line
// (radius 637 m, D1) plus or minus half of 3 lanes of 3.2 m.
constexpr double ring_radius_m = 637.0;
constexpr double ring_half_width_m = 1.5 * 3.2;

// No vType may go faster (vtypes.add.xml sets maxSpeed to at most this):
// it bounds how many times a route must repeat to last the run.
constexpr double max_vehicle_speed_mps = 200.0 / 3.6;

// netconvert options (part of the scenario hash). The coordinates stay in
// the report's frame; no internal junction links avoids SUMO 1.15's
// lane-change assertion on rings.
const std::vector<std::string> netconvert_options = {
    "--node-files",      "scenario/ring.nod.xml",
    "--edge-files",      "scenario/ring.edg.xml",
    "--offset.disable-normalization", "true",
    "--no-internal-links", "true",
    "--no-turnarounds",  "true",
    "--output-file",     "ring.net.xml",
};

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) {
        throw Error(fmt::format("cannot read '{}': {}", p.string(), std::strerror(errno)));
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_text(const fs::path& p, std::string_view text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
        throw Error(fmt::format("cannot write '{}': {}", p.string(), std::strerror(errno)));
    }
}

// The program named by env var `env` (a path, or a name looked up on PATH),
// else `name` on PATH; empty when there is none.
fs::path find_program(const char* env, const char* name) {
    const char* override_ = std::getenv(env);
    const std::string want = override_ != nullptr && *override_ != '\0' ? override_ : name;
    if (want.find('/') != std::string::npos) {
        return ::access(want.c_str(), X_OK) == 0 ? fs::absolute(want) : fs::path();
    }
    const char* path = std::getenv("PATH");
    std::string_view rest = path != nullptr ? path : "/usr/bin:/bin";
    while (true) {
        const auto colon = rest.find(':');
        const auto dir = rest.substr(0, colon);
        const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / want;
        if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) {
            return fs::absolute(candidate);
        }
        if (colon == std::string_view::npos) {
            return {};
        }
        rest.remove_prefix(colon + 1);
    }
}

// A child process in `cwd` whose stdout and stderr come back through one
// pipe, line by line (SUMO ends its step lines with '\r').
class Child {
public:
    Child(const fs::path& program, const std::vector<std::string>& args, const fs::path& cwd) {
        int fds[2];
        if (::pipe(fds) != 0) {
            throw Error(fmt::format("cannot start '{}': {}", program.string(), std::strerror(errno)));
        }
        m_pid = ::fork();
        if (m_pid < 0) {
            throw Error(fmt::format("cannot start '{}': {}", program.string(), std::strerror(errno)));
        }
        if (m_pid == 0) {
            // Its own process group: a Ctrl-C reaches davn alone, which
            // passes it on once (SUMO treats a second one as "stop now").
            ::setpgid(0, 0);
            ::close(fds[0]);
            const int devnull = ::open("/dev/null", O_RDONLY);
            ::dup2(devnull, 0);
            ::dup2(fds[1], 1);
            ::dup2(fds[1], 2);
            ::close(fds[1]);
            if (::chdir(cwd.c_str()) != 0) {
                std::fprintf(stderr, "cannot enter %s: %s\n", cwd.c_str(), std::strerror(errno));
                ::_exit(127);
            }
            // Without SUMO_HOME, SUMO warns that it cannot validate its XML.
            if (std::getenv("SUMO_HOME") == nullptr && fs::is_directory("/usr/share/sumo")) {
                ::setenv("SUMO_HOME", "/usr/share/sumo", 1);
            }
            std::vector<char*> argv;
            argv.push_back(const_cast<char*>(program.c_str()));
            for (const auto& a : args) {
                argv.push_back(const_cast<char*>(a.c_str()));
            }
            argv.push_back(nullptr);
            ::execv(program.c_str(), argv.data());
            std::fprintf(stderr, "cannot run %s: %s\n", program.c_str(), std::strerror(errno));
            ::_exit(127);
        }
        ::close(fds[1]);
        m_fd = fds[0];
    }
    ~Child() {
        if (m_fd >= 0) {
            ::close(m_fd);
        }
        if (m_pid > 0 && !m_waited) {
            int st = 0;
            ::waitpid(m_pid, &st, 0);
        }
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;

    pid_t pid() const noexcept { return m_pid; }

    // Calls on_line for each line of output until the child closes it.
    template <typename F>
    void read_lines(F&& on_line) {
        std::string pending;
        char buf[8192];
        while (true) {
            const ssize_t n = ::read(m_fd, buf, sizeof buf);
            if (n < 0 && errno == EINTR) {
                continue;
            }
            if (n <= 0) {
                break;
            }
            for (ssize_t i = 0; i < n; ++i) {
                const char c = buf[i];
                if (c == '\n' || c == '\r') {
                    on_line(std::string_view(pending));
                    pending.clear();
                } else {
                    pending.push_back(c);
                }
            }
        }
        if (!pending.empty()) {
            on_line(std::string_view(pending));
        }
    }

    // Exit status, or 128 + the signal that ended the child.
    int wait() {
        int st = 0;
        while (::waitpid(m_pid, &st, 0) < 0) {
            if (errno != EINTR) {
                m_waited = true;
                return -1;
            }
        }
        m_waited = true;
        return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }

private:
    pid_t m_pid = -1;
    int m_fd = -1;
    bool m_waited = false;
};

// While SUMO runs, SIGINT, SIGTERM and SIGHUP are passed on to it, so a
// scheduler's time-out still ends in a recorded (failed) run folder.
volatile std::sig_atomic_t g_forward_pid = 0;
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void forward_signal(int sig) {
    g_stop_signal = sig;
    if (g_forward_pid > 0) {
        ::kill(static_cast<pid_t>(g_forward_pid), sig);
    }
}

class SignalForward {
public:
    explicit SignalForward(pid_t pid) {
        g_stop_signal = 0;
        g_forward_pid = pid;
        struct sigaction sa {};
        sa.sa_handler = forward_signal;
        sigemptyset(&sa.sa_mask);
        for (std::size_t i = 0; i < std::size(m_signals); ++i) {
            ::sigaction(m_signals[i], &sa, &m_old[i]);
        }
    }
    ~SignalForward() {
        for (std::size_t i = 0; i < std::size(m_signals); ++i) {
            ::sigaction(m_signals[i], &m_old[i], nullptr);
        }
        g_forward_pid = 0;
    }
    SignalForward(const SignalForward&) = delete;
    SignalForward& operator=(const SignalForward&) = delete;

private:
    static constexpr int m_signals[] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction m_old[3] {};
};

struct ChildOutput {
    int status = -1;
    std::string text;
};

ChildOutput run_capture(const fs::path& program, const std::vector<std::string>& args,
                        const fs::path& cwd) {
    Child child(program, args, cwd);
    ChildOutput out;
    child.read_lines([&](std::string_view line) {
        if (!line.empty()) {
            out.text.append(line);
            out.text.push_back('\n');
        }
    });
    out.status = child.wait();
    return out;
}

std::string trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) {
        s.remove_prefix(1);
    }
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
        s.remove_suffix(1);
    }
    return std::string(s);
}

std::vector<std::string> split_lines(std::string_view text) {
    std::vector<std::string> lines;
    std::size_t pos = 0;
    while (pos < text.size()) {
        auto nl = text.find('\n', pos);
        if (nl == std::string_view::npos) {
            nl = text.size();
        }
        lines.emplace_back(text.substr(pos, nl - pos));
        pos = nl + 1;
    }
    return lines;
}

std::vector<std::string> last_lines(const fs::path& file, std::size_t n) {
    std::error_code ec;
    if (!fs::exists(file, ec)) {
        return {};
    }
    auto lines = split_lines(read_text(file));
    std::erase_if(lines, [](const std::string& l) { return trim(l).empty(); });
    if (lines.size() > n) {
        lines.erase(lines.begin(), lines.end() - static_cast<std::ptrdiff_t>(n));
    }
    return lines;
}

// Seconds with 2 decimals (SUMO's own notation) from milliseconds.
std::string seconds_text(std::int64_t ms) {
    return fmt::format("{}.{:02}", ms / 1000, (ms % 1000) / 10);
}

// Lane lengths of the ring edges, read from `length` of lane EDGE_0 in the net.
std::vector<RingEdge> ring_from_net(const fs::path& net) {
    const std::string text = read_text(net);
    std::vector<RingEdge> ring;
    for (const char* id : ring_edge_ids) {
        const std::string key = fmt::format("<lane id=\"{}_0\"", id);
        const auto at = text.find(key);
        const auto end = at == std::string::npos ? at : text.find('>', at);
        const auto len = end == std::string::npos ? end : text.find(" length=\"", at);
        if (len == std::string::npos || len > end) {
            throw Error(fmt::format("cannot find the length of lane '{}_0' in '{}'", id,
                                    net.string()));
        }
        const auto start = len + 9;
        const auto stop = text.find('"', start);
        RingEdge e;
        e.id = id;
        try {
            e.length_m = std::stod(text.substr(start, stop - start));
        } catch (const std::exception&) {
            e.length_m = 0.0;
        }
        if (!(e.length_m > 0.0)) {
            throw Error(fmt::format("cannot read the length of lane '{}_0' in '{}'", id,
                                    net.string()));
        }
        ring.push_back(e);
    }
    return ring;
}

std::string sumo_config(const TrafficOptions& o) {
    const std::int64_t end_ms = o.warmup_ms + o.duration_ms;
    return fmt::format(
        R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by davn traffic: the exact SUMO configuration of this run. -->
<configuration>
    <input>
        <net-file value="ring.net.xml"/>
        <route-files value="routes.rou.xml"/>
        <additional-files value="scenario/vtypes.add.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{end}"/>
        <step-length value="0.4"/>
    </time>
    <processing>
        <step-method.ballistic value="true"/>
        <time-to-teleport value="-1"/>
        <collision.action value="warn"/>
        <collision.mingap-factor value="0"/>
    </processing>
    <random_number>
        <seed value="{seed}"/>
    </random_number>
    <output>
        <fcd-output value="fcd.xml.gz"/>
        <fcd-output.max-leader-distance value="100"/>
        <fcd-output.acceleration value="true"/>
        <device.fcd.begin value="{begin}"/>
        <collision-output value="collisions.xml"/>
    </output>
    <report>
        <log value="sumo.log"/>
        <step-log.period value="25"/>
    </report>
</configuration>
)",
        fmt::arg("end", seconds_text(end_ms)), fmt::arg("seed", o.seed),
        fmt::arg("begin", seconds_text(o.warmup_ms)));
}

std::uint64_t count_collisions(const fs::path& file, bool& closed) {
    closed = false;
    std::error_code ec;
    if (!fs::exists(file, ec)) {
        return 0;
    }
    const std::string text = read_text(file);
    std::uint64_t n = 0;
    for (auto at = text.find("<collision "); at != std::string::npos;
         at = text.find("<collision ", at + 1)) {
        ++n;
    }
    closed = text.find("</collisions>") != std::string::npos ||
             text.find("<collisions/>") != std::string::npos;
    return n;
}

// Every regular file under `dir` except the manifest, by relative path.
json file_hashes(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) {
            continue;
        }
        const auto rel = fs::relative(entry.path(), dir).generic_string();
        if (rel == "manifest.json") {
            continue;
        }
        files[rel] = sha256_file(entry.path());
    }
    json j = json::object();
    for (const auto& [name, hash] : files) {
        j[name] = hash;
    }
    return j;
}

// Why the recorded FCD is not the complete run, or nothing.
std::optional<std::string> check_fcd(const ingest::FcdScan& s, const TrafficOptions& o,
                                     int vehicles) {
    if (!s.intact) {
        return "fcd.xml.gz is cut off (the gzip stream ends early)";
    }
    if (!s.closed) {
        return "fcd.xml.gz is not closed (no </fcd-export>)";
    }
    const auto expected_steps = static_cast<std::size_t>(o.duration_ms / traffic_step_ms);
    const std::int64_t last_ms = o.warmup_ms + o.duration_ms - traffic_step_ms;
    if (s.times_ms.empty()) {
        return "fcd.xml.gz holds no timestep";
    }
    if (s.times_ms.back() != last_ms) {
        return fmt::format("fcd.xml.gz ends at time {} s, not at the last step {} s",
                           seconds_text(s.times_ms.back()), seconds_text(last_ms));
    }
    if (s.times_ms.size() != expected_steps) {
        return fmt::format("fcd.xml.gz holds {} timesteps, not {}", s.times_ms.size(),
                           expected_steps);
    }
    for (std::size_t i = 0; i < s.times_ms.size(); ++i) {
        const std::int64_t want = o.warmup_ms + static_cast<std::int64_t>(i) * traffic_step_ms;
        if (s.times_ms[i] != want) {
            return fmt::format("timestep {} of fcd.xml.gz is at {} s, not {} s", i + 1,
                               seconds_text(s.times_ms[i]), seconds_text(want));
        }
        if (s.vehicles[i] != static_cast<std::uint32_t>(vehicles)) {
            return fmt::format("timestep {} s of fcd.xml.gz holds {} vehicles, not {}",
                               seconds_text(s.times_ms[i]), s.vehicles[i], vehicles);
        }
    }
    if (s.radius_min_m < ring_radius_m - ring_half_width_m ||
        s.radius_max_m > ring_radius_m + ring_half_width_m) {
        return fmt::format("fcd.xml.gz has positions {:.2f} to {:.2f} m from (0,0), outside the "
                           "ring's band {:.1f} to {:.1f} m",
                           s.radius_min_m, s.radius_max_m, ring_radius_m - ring_half_width_m,
                           ring_radius_m + ring_half_width_m);
    }
    return std::nullopt;
}

fs::path require_sumo() {
    const fs::path sumo = find_program("DAVN_SUMO", "sumo");
    if (sumo.empty()) {
        throw Error("cannot find 'sumo' (or the program named by DAVN_SUMO); install it with "
                    "'apt-get install sumo sumo-tools' or 'make deps'");
    }
    return sumo;
}

// "Eclipse SUMO sumo Version 1.15.0": the first line `PROGRAM --version` prints.
std::string first_line_of_version(const fs::path& program, const fs::path& cwd) {
    const auto out = run_capture(program, {"--version"}, cwd);
    if (out.status != 0 || out.text.empty()) {
        return "unknown";
    }
    return trim(split_lines(out.text).front());
}

bool is_decimal_shape(std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return (c >= '0' && c <= '9') || c == '.';
    });
}

} // namespace

std::int64_t parse_seconds_ms(std::string_view text, std::string_view argument) {
    const std::string t = trim(text);
    const auto dot = t.find('.');
    const bool ok_shape =
        is_decimal_shape(t) && std::count(t.begin(), t.end(), '.') <= 1 && t != ".";
    if (!ok_shape) {
        throw UsageError(fmt::format("invalid {} '{}': expected seconds as a non-negative decimal",
                                     argument, text));
    }
    const std::string whole = t.substr(0, dot);
    const std::string frac = dot == std::string::npos ? "" : t.substr(dot + 1);
    if (whole.size() > 12) {
        throw UsageError(fmt::format("invalid {} '{}': too large", argument, text));
    }
    std::int64_t ms = 0;
    for (char c : whole) {
        ms = ms * 10 + (c - '0');
    }
    ms *= 1000;
    std::int64_t scale = 100;
    for (std::size_t i = 0; i < frac.size(); ++i) {
        const int d = frac[i] - '0';
        if (i < 3) {
            ms += d * scale;
            scale /= 10;
        } else if (d != 0) {
            throw UsageError(fmt::format("invalid {} '{}': finer than a millisecond", argument,
                                         text));
        }
    }
    return ms;
}

void validate(const TrafficOptions& o) {
    if (!(o.density_veh_per_km > 0.0) || !std::isfinite(o.density_veh_per_km)) {
        throw UsageError(fmt::format("invalid --density {}: must be a number above 0",
                                     o.density_veh_per_km));
    }
    if (vehicle_count(o.density_veh_per_km) < 1) {
        throw UsageError(fmt::format("invalid --density {}: gives no vehicle on the 4.002 km ring",
                                     o.density_veh_per_km));
    }
    if (!(o.aggressive_share >= 0.0 && o.aggressive_share <= 1.0)) {
        throw UsageError(fmt::format("invalid --aggressive {}: must lie in [0, 1]",
                                     o.aggressive_share));
    }
    if (!(o.emergency_share >= 0.0 && o.emergency_share <= 1.0)) {
        throw UsageError(fmt::format("invalid --emergency {}: must lie in [0, 1]",
                                     o.emergency_share));
    }
    if (o.aggressive_share + o.emergency_share > 1.0) {
        throw UsageError(fmt::format("invalid --aggressive {} with --emergency {}: the shares sum "
                                     "above 1",
                                     o.aggressive_share, o.emergency_share));
    }
    if (o.duration_ms <= 0 || o.duration_ms % traffic_step_ms != 0) {
        throw UsageError(fmt::format("invalid --duration {} s: must be a positive multiple of the "
                                     "0.4 s step",
                                     seconds_text(o.duration_ms)));
    }
    if (o.warmup_ms < 0 || o.warmup_ms % traffic_step_ms != 0) {
        throw UsageError(fmt::format("invalid --warmup {} s: must be a non-negative multiple of "
                                     "the 0.4 s step",
                                     seconds_text(o.warmup_ms)));
    }
    // SUMO's --seed is an int: it ignores larger values and runs with its default seed.
    if (o.seed > 2147483647u) {
        throw UsageError(fmt::format("invalid --seed {}: SUMO takes seeds from 0 to 2147483647", o.seed));
    }
    if (o.run_dir.empty()) {
        throw UsageError("missing -o RUN_DIR");
    }
}

std::string sumo_version() {
    return first_line_of_version(require_sumo(), fs::temp_directory_path());
}

fs::path default_scenario_dir() {
    return fs::path(DAVN_SOURCE_SCENARIO_DIR);
}

std::string scenario_hash(const fs::path& scenario_dir) {
    Sha256 h;
    h.update(std::string_view("davn ring scenario\n"));
    for (const char* name : scenario_files) {
        const fs::path p = scenario_dir / name;
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) {
            throw Error(fmt::format("cannot find scenario file '{}'", p.string()));
        }
        h.update(fmt::format("{} {}\n", name, sha256_file(p)));
    }
    h.update(std::string_view("netconvert"));
    for (const auto& a : netconvert_options) {
        h.update(fmt::format(" {}", a));
    }
    h.update(std::string_view("\n"));
    return h.hex_digest();
}

std::string traffic_job_key(const TrafficOptions& o, std::string_view sumo_version,
                            std::string_view scenario_sha256) {
    // Shares and density in "%.17g" round-trip exactly; the string is the
    // key's definition (docs/TRAFFIC.md). The version names the way davn
    // turns these into SUMO inputs (routes, config): bump it when that
    // changes, so sweeps do not reuse runs made the old way.
    // v2: vehicles evenly spaced on each lane when the lanes do not divide N.
    const auto text = fmt::format(
        "davn traffic job v2\nsumo {}\nscenario {}\ndensity {:.17g}\nseed {}\nduration_ms {}\n"
        "warmup_ms {}\nstep_ms {}\naggressive {:.17g}\nemergency {:.17g}\n",
        sumo_version, scenario_sha256, o.density_veh_per_km, o.seed, o.duration_ms, o.warmup_ms,
        traffic_step_ms, o.aggressive_share, o.emergency_share);
    return sha256_hex(text);
}

json load_run_manifest(const fs::path& run_dir) {
    const fs::path p = run_dir / "manifest.json";
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
        throw Error(fmt::format("cannot use run folder '{}': it has no manifest.json",
                                run_dir.string()));
    }
    json j;
    try {
        j = json::parse(read_text(p));
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot parse '{}': {}", p.string(), e.what()));
    }
    const auto status = j.is_object() && j.contains("status") && j["status"].is_string()
                            ? j["status"].get<std::string>()
                            : std::string("(none)");
    if (status != "ok") {
        throw Error(fmt::format("cannot use run folder '{}': its manifest says status '{}', not "
                                "'ok'",
                                run_dir.string(), status));
    }
    return j;
}

TrafficResult run_traffic(const TrafficOptions& o) {
    validate(o);
    const auto wall_start = std::chrono::steady_clock::now();

    const fs::path scenario = o.scenario_dir.empty() ? default_scenario_dir() : o.scenario_dir;
    const std::string scenario_sha = scenario_hash(scenario);

    AtomicOutput out(o.run_dir, o.force, AtomicOutput::Kind::directory);
    const fs::path dir = out.temp_path();

    const fs::path sumo = require_sumo();
    const fs::path netconvert = find_program("DAVN_NETCONVERT", "netconvert");
    if (netconvert.empty()) {
        throw Error("cannot find 'netconvert' (or the program named by DAVN_NETCONVERT); install "
                    "it with 'apt-get install sumo sumo-tools' or 'make deps'");
    }
    const std::string sumo_version_text = first_line_of_version(sumo, dir);

    const std::string netconvert_version = first_line_of_version(netconvert, dir);

    TrafficResult result;
    result.counts = vehicle_quotas(vehicle_count(o.density_veh_per_km), o.aggressive_share,
                                   o.emergency_share);

    json manifest;
    manifest["format"] = "davn-traffic-run/1";
    manifest["status"] = "running";
    manifest["davn"] = {{"version", std::string(version())}, {"commit", std::string(git_commit())}};
    manifest["sumo"] = {{"version", sumo_version_text}, {"program", sumo.string()}};
    manifest["netconvert"] = {{"version", netconvert_version}, {"program", netconvert.string()}};
    manifest["command_line"] = o.command_line;
    manifest["job"] = traffic_job_key(o, sumo_version_text, scenario_sha);
    manifest["scenario"] = {{"name", "ring"}, {"sha256", scenario_sha}};
    manifest["parameters"] = {
        {"density_veh_per_km", o.density_veh_per_km},
        {"seed", o.seed},
        {"duration_ms", o.duration_ms},
        {"warmup_ms", o.warmup_ms},
        {"step_ms", traffic_step_ms},
        {"aggressive_share", o.aggressive_share},
        {"emergency_share", o.emergency_share},
    };
    manifest["vehicles"] = {{"total", result.counts.total},
                            {"ordinary", result.counts.ordinary},
                            {"aggressive", result.counts.aggressive},
                            {"emergency", result.counts.emergency}};

    std::optional<std::string> failure;
    int sumo_status = -1;
    std::optional<ingest::FcdScan> summary;
    try {
        fs::create_directory(dir / "scenario");
        for (const char* name : scenario_files) {
            fs::copy_file(scenario / name, dir / "scenario" / name);
        }

        const auto nc = run_capture(netconvert, netconvert_options, dir);
        write_text(dir / "netconvert.log", nc.text);
        if (nc.status != 0) {
            failure = fmt::format("netconvert exited with status {}", nc.status);
        }

        if (!failure) {
            const auto ring = ring_from_net(dir / "ring.net.xml");
            double circumference = 0.0;
            for (const auto& e : ring) {
                circumference += e.length_m;
            }
            const double end_s = static_cast<double>(o.warmup_ms + o.duration_ms) / 1000.0;
            const int repeat =
                static_cast<int>(std::ceil(end_s * max_vehicle_speed_mps / circumference)) + 1;
            const auto plan = plan_routes(result.counts, o.seed, ring, ring_lanes);
            write_text(dir / "routes.rou.xml", routes_xml(plan, ring, repeat));
            write_text(dir / "run.sumocfg", sumo_config(o));

            const double total_s = end_s;
            std::optional<Progress> progress;
            if (o.show_progress) {
                progress.emplace("sumo", total_s, "s");
            }
            std::string console;
            Child child(sumo, {"-c", "run.sumocfg"}, dir);
            SignalForward forward(child.pid());
            child.read_lines([&](std::string_view line) {
                if (line.starts_with("Step #")) {
                    if (progress) {
                        progress->update(std::atof(std::string(line.substr(6, 16)).c_str()));
                    }
                    return;
                }
                if (!trim(line).empty()) {
                    console.append(line);
                    console.push_back('\n');
                }
            });
            sumo_status = child.wait();
            if (progress) {
                progress->finish();
            }
            // SUMO's log (sumo.log) repeats its console messages; keep the
            // console only for what the log lacks (e.g. a crash before the
            // log was opened).
            std::string extra;
            {
                std::error_code ec;
                const auto logged = fs::exists(dir / "sumo.log", ec)
                                        ? split_lines(read_text(dir / "sumo.log"))
                                        : std::vector<std::string>{};
                const std::set<std::string> seen(logged.begin(), logged.end());
                for (const auto& line : split_lines(console)) {
                    if (!seen.contains(line)) {
                        extra += line;
                        extra += '\n';
                    }
                }
            }
            if (!extra.empty()) {
                write_text(dir / "sumo-console.log", extra);
            }

            if (g_stop_signal != 0) {
                failure = fmt::format("stopped by signal {} (SIG{}) while sumo ran",
                                      static_cast<int>(g_stop_signal),
                                      ::sigabbrev_np(g_stop_signal));
            } else if (sumo_status != 0) {
                failure = fmt::format("sumo exited with status {}", sumo_status);
            } else if (!fs::exists(dir / "fcd.xml.gz")) {
                failure = "sumo wrote no fcd.xml.gz";
            } else {
                summary = ingest::scan_fcd(dir / "fcd.xml.gz");
                failure = check_fcd(*summary, o, result.counts.total);
            }
            // SUMO writes the collision file as it goes; a run cut short
            // may leave it without its root's end tag.
            bool collisions_closed = false;
            result.collisions = count_collisions(dir / "collisions.xml", collisions_closed);
            if (!failure && !collisions_closed) {
                failure = "collisions.xml is missing or not closed (no </collisions>)";
            }
        }
    } catch (const Error& e) {
        failure = e.what();
    } catch (const fs::filesystem_error& e) {
        failure = e.what();
    }

    manifest["sumo"]["exit_status"] = sumo_status;
    if (summary) {
        manifest["recording"] = {
            {"timesteps", summary->times_ms.size()},
            {"first_time_ms", summary->times_ms.empty() ? json(nullptr) : json(summary->times_ms.front())},
            {"last_time_ms", summary->times_ms.empty() ? json(nullptr) : json(summary->times_ms.back())},
            {"records", summary->records},
            {"fcd_decompressed_bytes", summary->bytes},
            {"radius_min_m", summary->radius_min_m},
            {"radius_max_m", summary->radius_max_m},
        };
    }
    manifest["collision_records"] = result.collisions;
    result.ok = !failure.has_value();
    manifest["status"] = result.ok ? "ok" : "failed";
    if (failure) {
        manifest["failure"] = *failure;
        result.failure = *failure;
    }
    result.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    manifest["wall_time_s"] = std::round(result.wall_time_s * 1000.0) / 1000.0;
    manifest["files"] = file_hashes(dir);
    write_text(dir / "manifest.json", manifest.dump(2) + "\n");

    if (result.ok) {
        out.commit();
        result.run_dir = o.run_dir;
    } else {
        result.log_tail = last_lines(dir / "sumo.log", 15);
        if (result.log_tail.empty()) {
            result.log_tail = last_lines(dir / "sumo-console.log", 15);
        }
        if (result.log_tail.empty()) {
            result.log_tail = last_lines(dir / "netconvert.log", 15);
        }
        fs::path failed = o.run_dir;
        failed += ".failed";
        out.keep_as(failed);
        result.run_dir = failed;
    }
    return result;
}

} // namespace davn::pipeline
