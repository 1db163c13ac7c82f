// SPDX-License-Identifier: MIT
#include "traffic/run.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/process.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "common/version.hpp"
#include "traffic/demand.hpp"
#include "traffic/manifest.hpp"
#include "traffic/scenario.hpp"
#include "traffic/sumo.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

namespace davn::traffic {

namespace fs = std::filesystem;

namespace {

// What a run's SUMO reads beside its network: route and additional files,
// relative to the run folder.
struct SumoInputs {
    std::vector<std::string> routes, additional;
};

// The exact SUMO configuration of a run (its run.sumocfg).
std::string sumo_config(const Parameters& p, const SumoInputs& in, const std::string& fcd_attributes) {
    const auto scale = p.demand == Demand::scale
                           ? fmt::format("        <scale value=\"{}\"/>\n", value_text(p.scale))
                           : std::string();
    return fmt::format(
        R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by davn traffic: the exact SUMO configuration of this run. -->
<configuration>
    <input>
        <net-file value="{net}"/>
        <route-files value="{routes}"/>
        <additional-files value="{additional}"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{end}"/>
        <step-length value="{step}"/>
    </time>
    <processing>
        <step-method.ballistic value="true"/>
        <time-to-teleport value="-1"/>
        <collision.action value="warn"/>
        <collision.mingap-factor value="0"/>
{scale}    </processing>
    <random_number>
        <seed value="{seed}"/>
    </random_number>
    <output>
        <fcd-output value="{fcd}"/>
        <fcd-output.max-leader-distance value="100"/>
        <fcd-output.acceleration value="true"/>
        <fcd-output.attributes value="{attributes}"/>
        <device.fcd.begin value="{begin}"/>
        <collision-output value="collisions.xml"/>
    </output>
    <report>
        <log value="sumo.log"/>
        <step-log.period value="25"/>
    </report>
</configuration>
)",
        fmt::arg("net", network_file_name), fmt::arg("routes", fmt::join(in.routes, ",")),
        fmt::arg("additional", fmt::join(in.additional, ",")), fmt::arg("scale", scale),
        fmt::arg("end", seconds_text(p.warmup_ms + p.duration_ms)), fmt::arg("step", seconds_text(step_ms)),
        fmt::arg("seed", p.seed), fmt::arg("begin", seconds_text(p.warmup_ms)),
        fmt::arg("attributes", fcd_attributes), fmt::arg("fcd", fcd_fifo_name));
}

// Every regular file under `dir` except the manifest, by relative path;
// `known` holds digests computed as the files were written.
std::map<std::string, std::string> file_hashes(const fs::path& dir, const std::map<std::string, std::string>& known) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) {
            continue;
        }
        const auto rel = fs::relative(entry.path(), dir).generic_string();
        if (rel == "manifest.json") continue;
        const auto k = known.find(rel);
        files[rel] = k != known.end() ? k->second : sha256_file(entry.path());
    }
    return files;
}

std::vector<std::string> last_lines(const fs::path& file, std::size_t n) {
    std::error_code ec;
    if (!fs::exists(file, ec)) {
        return {};
    }
    auto lines = split_lines(read_file(file));
    std::erase_if(lines, [](const std::string& l) { return trim(l).empty(); });
    if (lines.size() > n) {
        lines.erase(lines.begin(), lines.end() - static_cast<std::ptrdiff_t>(n));
    }
    return lines;
}

// How far a recorded position may lie outside the road's box: a front
// bumper sits on a lane's shape, which the box of the shapes holds; this
// is rounding, and the width of lanes outside the network's boundary.
constexpr double area_margin_m = 10.0;

// Why the recorded FCD is not the complete run, or nothing. `vehicles`: how
// many every timestep holds (demand by density), or nothing (vehicles come
// and go). `road`: the box every position lies in.
std::optional<std::string> check_fcd(const FcdRecord& s, const Parameters& p, std::optional<int> vehicles,
                                     const Area& road) {
    if (!s.closed) {
        return "fcd.xml.gz is not closed (no </fcd-export>)";
    }
    const auto expected_steps = static_cast<std::size_t>(p.duration_ms / step_ms);
    const std::int64_t last_ms = p.warmup_ms + p.duration_ms - step_ms;
    if (s.times_ms.empty()) {
        return "fcd.xml.gz holds no timestep";
    }
    if (s.times_ms.back() != last_ms) {
        return fmt::format("fcd.xml.gz ends at time {} s, not at the last step {} s", seconds_text(s.times_ms.back()),
                           seconds_text(last_ms));
    }
    if (s.times_ms.size() != expected_steps) {
        return fmt::format("fcd.xml.gz holds {} timesteps, not {}", s.times_ms.size(), expected_steps);
    }
    for (std::size_t i = 0; i < s.times_ms.size(); ++i) {
        const std::int64_t want = p.warmup_ms + static_cast<std::int64_t>(i) * step_ms;
        if (s.times_ms[i] != want) {
            return fmt::format("timestep {} of fcd.xml.gz is at {} s, not {} s", i + 1, seconds_text(s.times_ms[i]),
                               seconds_text(want));
        }
        if (vehicles && s.vehicles[i] != static_cast<std::uint32_t>(*vehicles)) {
            return fmt::format("timestep {} s of fcd.xml.gz holds {} vehicles, not {}", seconds_text(s.times_ms[i]),
                               s.vehicles[i], *vehicles);
        }
    }
    if (s.records == 0) {
        return "fcd.xml.gz holds no vehicle: the demand put none on the road";
    }
    const auto& e = s.extent;
    if (e.x_min_m < road.x_min_m - area_margin_m || e.y_min_m < road.y_min_m - area_margin_m ||
        e.x_max_m > road.x_max_m + area_margin_m || e.y_max_m > road.y_max_m + area_margin_m) {
        return fmt::format("fcd.xml.gz has positions in x {:.2f} to {:.2f} m, y {:.2f} to {:.2f} m, outside the "
                           "road's x {:.2f} to {:.2f} m, y {:.2f} to {:.2f} m",
                           e.x_min_m, e.x_max_m, e.y_min_m, e.y_max_m, road.x_min_m, road.x_max_m, road.y_min_m,
                           road.y_max_m);
    }
    return std::nullopt;
}

// Why collisions.xml is not a complete collision output, or nothing; the
// number of its records in `count`.
std::optional<std::string> check_collisions(RunReader& reader, const fs::path& file, std::uint64_t& count) {
    std::error_code ec;
    if (!fs::exists(file, ec)) {
        return "collisions.xml is missing or not closed (SUMO wrote none)";
    }
    try {
        count = reader.count_collisions(file);
    } catch (const Error& e) {
        return fmt::format("collisions.xml is missing or not closed ({})", e.what());
    }
    return std::nullopt;
}

// SUMO's console, minus what its own log (sumo.log) repeats: what the log
// lacks, such as a crash before the log was opened.
std::string console_extra(const std::string& console, const fs::path& dir) {
    std::error_code ec;
    const auto logged = fs::exists(dir / "sumo.log", ec) ? split_lines(read_file(dir / "sumo.log"))
                                                          : std::vector<std::string>{};
    const std::set<std::string> seen(logged.begin(), logged.end());
    std::string extra;
    for (const auto& line : split_lines(console)) {
        if (!seen.contains(line)) {
            extra += line;
            extra += '\n';
        }
    }
    return extra;
}

} // namespace

namespace {

using Env = Environment;

// The manifest of a run about to start: its inputs and the programs that
// make it. Refuses a planned job on a machine with another SUMO or scenario.
Manifest start_manifest(const RunOptions& o, const Scenario& scenario, const fs::path& sumo,
                        const fs::path& netconvert) {
    Manifest m;
    m.inputs.parameters = o.parameters;
    m.inputs.scenario_sha256 = scenario.sha256;
    m.inputs.scenario_name = scenario.name;
    m.inputs.scenario_replay = scenario.replay;
    m.inputs.sumo_version = program_version(sumo);
    if (!o.expect_scenario_sha256.empty() && o.expect_scenario_sha256 != m.inputs.scenario_sha256) {
        throw Error(fmt::format("this job was planned for the scenario with sha256 {}, but the scenario at '{}' "
                                "has {}: plan the sweep again on this machine, or give it the planned scenario",
                                o.expect_scenario_sha256, scenario.dir.string(), m.inputs.scenario_sha256));
    }
    if (!o.expect_sumo_version.empty() && o.expect_sumo_version != m.inputs.sumo_version) {
        throw Error(fmt::format("this job was planned for '{}', but '{}' is '{}': plan the sweep again on this "
                                "machine, or run it where the planned SUMO is",
                                o.expect_sumo_version, sumo.string(), m.inputs.sumo_version));
    }
    m.davn_version = version();
    m.davn_commit = git_commit();
    m.sumo_program = sumo.string();
    m.netconvert_program = netconvert.string();
    m.netconvert_version = program_version(netconvert);
    m.command_line = o.command_line;
    m.job = job_key(m.inputs);
    m.clock = fmt::format("{} UTC (libfaketime)", frozen_clock);
    m.network = to_string(scenario.network);
    m.netconvert_args = scenario.netconvert_args;
    m.emergency_types = scenario.emergency_types;
    return m;
}

// What SUMO and netconvert run with: the frozen clock, and SUMO_HOME (without
// it, SUMO warns that it cannot validate its XML).
Env sumo_env() {
    Env env;
    std::error_code ec;
    if (std::getenv("SUMO_HOME") == nullptr && fs::is_directory("/usr/share/sumo", ec)) {
        env.emplace_back("SUMO_HOME", "/usr/share/sumo");
    }
    for (auto& v : frozen_clock_env()) env.push_back(std::move(v));
    return env;
}

// The box every recorded position lies in: the road's area and its lanes'
// shapes.
Area road_box(const Road& road) {
    Area box = road.area;
    for (const auto& l : road.lanes) {
        for (std::size_t i = 0; i < l.x_m.size(); ++i) {
            box.x_min_m = std::min(box.x_min_m, l.x_m[i]);
            box.x_max_m = std::max(box.x_max_m, l.x_m[i]);
            box.y_min_m = std::min(box.y_min_m, l.y_m[i]);
            box.y_max_m = std::max(box.y_max_m, l.y_m[i]);
        }
    }
    return box;
}

// What the run check holds the FCD to.
struct Expected {
    std::optional<int> vehicles;  // in every timestep
    Area box;                     // holds every position
    std::string failed_log;       // of the program that failed before SUMO, if one did
};

// The scenario's files, its network (netconvert), the demand and SUMO's
// configuration in the run folder `dir`; why not, or nothing.
std::optional<std::string> prepare_inputs(const fs::path& dir, const Scenario& scenario, const fs::path& netconvert,
                                          const Env& env, const Parameters& p, RunReader& reader, Manifest& manifest,
                                          Expected& expected) {
    for (const auto& name : scenario.files) {
        const auto to = dir / "scenario" / name;
        fs::create_directories(to.parent_path());
        fs::copy_file(scenario.dir / name, to);
    }
    if (scenario.network == NetworkKind::net) {
        fs::copy_file(scenario.dir / scenario.network_files.front(), dir / network_file_name);
    } else {
        Command nc;
        nc.program = netconvert;
        const auto home = sumo_home().string();
        for (auto a : scenario.netconvert_args) {
            if (const auto at = a.find("${SUMO_HOME}"); at != std::string::npos) a.replace(at, 12, home);
            nc.args.push_back(std::move(a));
        }
        nc.cwd = dir;
        nc.env = env;
        const auto built = capture(nc);
        write_file(dir / "netconvert.log", built.output);
        if (!built.status.ok()) {
            expected.failed_log = "netconvert.log";
            std::vector<std::string> inputs;
            for (const auto& f : scenario.network_files) inputs.push_back((scenario.dir / f).string());
            return fmt::format("netconvert exited with status {} on the network of scenario '{}' ({})",
                               built.status.shell_code(), scenario.name, fmt::join(inputs, ", "));
        }
    }
    const auto road = reader.road(dir / network_file_name);
    if (road.lanes.empty()) return fmt::format("the network of scenario '{}' has no lane", scenario.name);
    expected.box = road_box(road);
    Demanded demand;
    const auto failure = make_demand(scenario, p, road, dir, env, reader, demand);
    if (demand.counts) manifest.vehicles = *demand.counts;
    expected.failed_log = demand.failed_log;
    if (failure) return failure;
    if (demand.constant_vehicles) expected.vehicles = demand.counts->total;
    write_file(dir / "run.sumocfg",
               sumo_config(p, SumoInputs{demand.route_files, demand.additional_files}, reader.fcd_attributes()));
    return std::nullopt;
}

// The manifest's record of what the FCD held.
Recording recording_of(const FcdRecord& fcd) {
    Recording r;
    r.timesteps = fcd.times_ms.size();
    if (!fcd.times_ms.empty()) {
        r.first_time_ms = fcd.times_ms.front();
        r.last_time_ms = fcd.times_ms.back();
    }
    r.records = fcd.records;
    r.fcd_decompressed_bytes = fcd.xml_bytes;
    r.radius_min_m = fcd.radius_min_m;
    r.radius_max_m = fcd.radius_max_m;
    r.extent = fcd.extent;
    return r;
}

// Runs SUMO in `dir`, its FCD stored through `reader` as it passes; records
// what happened in `manifest` and `result`; why the run failed, or nothing.
// `forward` passes signals on to SUMO from its start until the run is
// recorded.
std::optional<std::string> run_sumo(const RunOptions& o, const fs::path& dir, const fs::path& sumo, const Env& env,
                                    RunReader& reader, Manifest& manifest, RunResult& result, const Expected& expected,
                                    std::map<std::string, std::string>& known_digests,
                                    std::optional<SignalForward>& forward) {
    const auto& p = o.parameters;
    const double end_s = static_cast<double>(p.warmup_ms + p.duration_ms) / 1000.0;
    std::optional<Progress> progress;
    if (o.show_progress) {
        progress.emplace("sumo", end_s, "s");
    }
    // SUMO writes plain XML into a FIFO; the sink stores it compressed and
    // checks it as it passes.
    auto fcd = reader.open_fcd(dir / fcd_fifo_name, dir / fcd_file_name);
    manifest.fcd_compression = fcd->compression();
    Command run;
    run.program = sumo;
    run.args = {"-c", "run.sumocfg"};
    run.cwd = dir;
    run.env = env;
    run.pipe_output = true;
    run.own_process_group = true;
    auto child = Process::start(run);
    std::string console;
    forward.emplace(child);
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
    const auto sumo_status = child.wait();
    result.sumo_ended = std::chrono::steady_clock::now();
    manifest.sumo_exit_status = sumo_status.shell_code();
    const int stop_signal = forward->received();
    forward->child_ended();

    const auto stored = fcd->finish();
    if (!stored.sha256.empty()) known_digests[fcd_file_name] = stored.sha256;
    if (progress) {
        progress->finish();
    }
    std::optional<std::string> failure;
    if (stop_signal != 0) {
        failure = fmt::format("stopped by {} while sumo ran", ExitStatus{-1, stop_signal}.text());
    } else if (manifest.sumo_exit_status != 0) {
        failure = sumo_status.signal != 0 ? fmt::format("sumo was killed by {}", sumo_status.text())
                                          : fmt::format("sumo exited with status {}", sumo_status.code);
    } else if (stored.failure) {
        failure = stored.failure;
    } else {
        manifest.recording = recording_of(stored);
        failure = check_fcd(stored, p, expected.vehicles, expected.box);
    }
    // After the reason above, which a failure to write this must not hide.
    if (const auto extra = console_extra(console, dir); !extra.empty()) {
        write_file(dir / "sumo-console.log", extra);
    }
    // SUMO writes the collision file as it goes; a run cut short may leave
    // it without its root's end tag.
    const auto collisions = check_collisions(reader, dir / "collisions.xml", result.collisions);
    return failure ? failure : collisions;
}

// A message of SUMO, netconvert or davn about a file of the run folder
// `dir`, naming the user's file instead: scenario/NAME is the scenario's
// NAME, and a network used as it is the scenario's.
std::string in_user_terms(std::string text, const fs::path& dir, const Scenario& s) {
    const auto replace_all = [&](const std::string& from, const std::string& to) {
        for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
            text.replace(at, from.size(), to);
    };
    replace_all((dir / "").string(), "");
    // A run folder's name only where a path starts: at the start, or after
    // a space or quote.
    const auto at_start = [&](const std::string& from, const std::string& to) {
        std::string out;
        for (std::size_t i = 0; i < text.size();) {
            const bool boundary = i == 0 || text[i - 1] == ' ' || text[i - 1] == '\'' || text[i - 1] == '"' ||
                                  text[i - 1] == '(';
            if (boundary && text.compare(i, from.size(), from) == 0) {
                out += to;
                i += from.size();
            } else {
                out += text[i++];
            }
        }
        text = std::move(out);
    };
    at_start("scenario/", (s.dir / "").string());
    if (s.network == NetworkKind::net) at_start(network_file_name, (s.dir / s.network_files.front()).string());
    return text;
}

// Writes the manifest and commits the run folder, or keeps it as
// RUN_DIR.failed with the last lines of its logs.
void record(const RunOptions& o, const Scenario& scenario, AtomicOutput& out, Manifest& manifest, RunResult& result,
            std::optional<std::string> failure, const std::string& failed_log,
            const std::map<std::string, std::string>& known_digests) {
    const fs::path dir = out.temp_path();
    if (failure) failure = in_user_terms(*failure, dir, scenario);
    manifest.collision_records = result.collisions;
    result.ok = !failure.has_value();
    manifest.status = result.ok ? "ok" : "failed";
    if (failure) {
        manifest.failure = result.failure = *failure;
    }
    std::error_code ec;
    try {
        manifest.files = file_hashes(dir, known_digests);
        write_file(dir / "manifest.json", manifest_text(manifest));
    } catch (const std::exception& e) {
        // A full disk: the run's own reason comes first, and what it left is
        // kept, without a manifest.
        const auto why = fmt::format("cannot record the run: {}", e.what());
        result.failure = failure ? fmt::format("{}; {}", *failure, why) : why;
        result.ok = false;
        fs::remove(dir / "manifest.json", ec);
    }
    if (result.ok) {
        out.commit();
        result.run_dir = o.run_dir;
        return;
    }
    // The log of what failed: SUMO's once it ran, else the program before it
    // that failed; none when davn's own check did.
    std::vector<std::string> logs{"sumo.log", "sumo-console.log"};
    std::error_code ec2;
    if (!fs::exists(dir / "sumo.log", ec2)) logs = {"sumo-console.log", failed_log};
    for (const auto& log : logs) {
        if (log.empty()) continue;
        result.log_tail = last_lines(dir / log, 15);
        if (!result.log_tail.empty()) {
            break;
        }
    }
    for (auto& line : result.log_tail) line = in_user_terms(std::move(line), dir, scenario);
    fs::path failed = o.run_dir;
    failed += ".failed";
    out.keep_as(failed);
    result.run_dir = failed;
}

} // namespace

RunResult run_traffic(const RunOptions& o, RunReader& reader) {
    validate(o.parameters);
    if (o.run_dir.empty()) {
        throw UsageError("missing -o RUN_DIR");
    }
    const auto wall_start = std::chrono::steady_clock::now();
    const auto scenario = o.scenario ? *o.scenario : load_scenario(default_scenario_dir());
    if (o.parameters.demand != scenario.demand) {
        throw UsageError(fmt::format("scenario '{}' takes its demand by {}, not by {}", scenario.name,
                                     to_string(scenario.demand), to_string(o.parameters.demand)));
    }
    const fs::path sumo = require_sumo();
    const fs::path netconvert = require_netconvert();
    Manifest manifest = start_manifest(o, scenario, sumo, netconvert);

    // A sweep's runs/ or a cluster job's folder may not exist yet.
    if (const auto parent = o.run_dir.lexically_normal().parent_path(); !parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec) throw Error(fmt::format("cannot make folder '{}': {}", parent.string(), ec.message()));
    }
    AtomicOutput out(o.run_dir, o.force, AtomicOutput::Kind::directory);
    const fs::path dir = out.temp_path();

    RunResult result;
    const auto env = sumo_env();
    std::optional<std::string> failure;
    std::map<std::string, std::string> known_digests;
    // From SUMO's start until the run is recorded: a signal then (a
    // scheduler's time-out) ends the run as failed, with the reason.
    std::optional<SignalForward> forward;
    Expected expected;
    try {
        failure = prepare_inputs(dir, scenario, netconvert, env, o.parameters, reader, manifest, expected);
        result.counts = manifest.vehicles;
        if (!failure) {
            failure = run_sumo(o, dir, sumo, env, reader, manifest, result, expected, known_digests, forward);
        }
    } catch (const std::exception& e) {
        failure = failure ? fmt::format("{}; {}", *failure, e.what()) : e.what();
    }
    if (forward && !failure) {
        if (const int s = forward->received(); s != 0)
            failure = fmt::format("stopped by {} after sumo ended", ExitStatus{-1, s}.text());
    }
    result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    record(o, scenario, out, manifest, result, failure, expected.failed_log, known_digests);
    return result;
}

} // namespace davn::traffic
