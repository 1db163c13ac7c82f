// SPDX-License-Identifier: MIT
#pragma once

// The parameters of a traffic run (D2): what `davn traffic` takes, a sweep's
// [traffic] table, a run's manifest, the traffic_* attributes of the traces
// and datasets made from it, a sweep's index, release names and datasheets.
//
// This is the one table of them. A new parameter is a member of Parameters,
// a row in for_each_parameter and a new version of job_key; everything that
// names, reads, writes, checks or prints a parameter loops over the table.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace davn::traffic {

// What a run simulates; the defaults are the report's mix (D2). Durations
// are whole milliseconds, written as seconds wherever people read or type
// them.
struct Parameters {
    double density_veh_per_km = 0.0;
    std::uint64_t seed = 0;
    std::int64_t duration_ms = 3'600'000;
    std::int64_t warmup_ms = 0;
    double aggressive_share = 0.15;
    double emergency_share = 0.03;
};

// The names of one parameter in each place it appears.
struct ParameterInfo {
    std::string_view name;       // the flag --NAME, messages, the run's job key
    std::string_view sweep_key;  // a sweep file's [traffic] key
    std::string_view json_key;   // the manifest's "parameters", JSON outputs; trace attribute traffic_JSON_KEY
    std::string_view index_key;  // a sweep's jobs.json and index.json, a release's record
    std::string_view label;      // a release's file names: d075-s1-w60
    std::string_view heading;    // a column of a table people read
    std::string_view unit;       // of the stored value
    std::string_view help;       // the flag's help
    bool required = false;       // davn traffic and sweeps must give it: no default
};

// A parameter whose value is a T: its names and its check, the rule a value
// breaks (nothing when it is fine). Rules over two parameters are check()'s.
template <class T> struct Parameter : ParameterInfo {
    std::optional<std::string> (*rule)(T value) = nullptr;
};

namespace detail {
std::optional<std::string> density_rule(double v);
std::optional<std::string> seed_rule(std::uint64_t v);
std::optional<std::string> duration_rule(std::int64_t ms);
std::optional<std::string> warmup_rule(std::int64_t ms);
std::optional<std::string> share_rule(double v);
} // namespace detail

// The table's rows (traffic::parameter::density, ...).
namespace parameter {
// clang-format off
inline constexpr Parameter<double> density{
    {"density", "densities", "density_veh_per_km", "density", "d", "veh/km", "veh/km",
     "vehicles per km of road, all lanes together", true},
    &detail::density_rule};
inline constexpr Parameter<std::uint64_t> seed{
    {"seed", "seeds", "seed", "traffic_seed", "s", "seed", "",
     "seed for SUMO and for the placement of vehicle kinds", true},
    &detail::seed_rule};
inline constexpr Parameter<std::int64_t> duration{
    {"duration", "duration", "duration_ms", "duration_s", "t", "duration (s)", "ms",
     "recorded seconds, a multiple of the 0.4 s step"},
    &detail::duration_rule};
inline constexpr Parameter<std::int64_t> warmup{
    {"warmup", "warmup", "warmup_ms", "warmup_s", "w", "warm-up (s)", "ms",
     "seconds simulated before recording starts (the FCD then begins at this time), a multiple of 0.4"},
    &detail::warmup_rule};
inline constexpr Parameter<double> aggressive{
    {"aggressive", "aggressive", "aggressive_share", "aggressive", "a", "aggressive", "1",
     "share of aggressive drivers"},
    &detail::share_rule};
inline constexpr Parameter<double> emergency{
    {"emergency", "emergency", "emergency_share", "emergency", "e", "emergency", "1",
     "share of emergency vehicles"},
    &detail::share_rule};
// clang-format on
} // namespace parameter

// Calls f(parameter, p.member...) for every parameter, in the table's order,
// with the same member of each argument: for_each_parameter(f, a, b) pairs
// a.seed with b.seed.
template <class F, class... P> constexpr void for_each_parameter(F&& f, P&&... p) {
    f(parameter::density, p.density_veh_per_km...);
    f(parameter::seed, p.seed...);
    f(parameter::duration, p.duration_ms...);
    f(parameter::warmup, p.warmup_ms...);
    f(parameter::aggressive, p.aggressive_share...);
    f(parameter::emergency, p.emergency_share...);
}

// Every parameter's names, in the table's order.
std::vector<ParameterInfo> parameter_infos();
const ParameterInfo* find_parameter_by_sweep_key(std::string_view key);

// A value as people read and type it, and as command lines carry it: a real
// in its shortest exact form ("0.15"), a whole number as it is, a duration
// in seconds ("3600", "60.4").
std::string value_text(double v);
std::string value_text(std::uint64_t v);
std::string value_text(std::int64_t ms);

// The inverse of value_text, for a flag's text: davn::UsageError "invalid
// --NAME 'TEXT': ..." when it is not such a value.
void parse_value(const ParameterInfo& p, std::string_view text, double& out);
void parse_value(const ParameterInfo& p, std::string_view text, std::uint64_t& out);
void parse_value(const ParameterInfo& p, std::string_view text, std::int64_t& out);

// The trace and dataset attribute of a parameter: "traffic_" + json_key.
std::string attribute_name(const ParameterInfo& p);

// A parameter outside what a run accepts: which one, its value as given,
// the rule it breaks, and for a rule over two parameters the other one.
struct Problem {
    const ParameterInfo* parameter = nullptr;
    std::string value;
    std::string rule;
    const ParameterInfo* other = nullptr;
    std::string other_value = {};
};
std::optional<Problem> check(const Parameters& p);

// check() as davn traffic's flags say it: UsageError "invalid --duration
// 3600.1 s: must be a positive multiple of the 0.4 s step".
void validate(const Parameters& p);

// The flags of `davn traffic` that make a run of `p`: "--density", "25",
// "--seed", "1", ... in the table's order. The one way sweeps, verify and
// release records write a run's command.
std::vector<std::string> command_args(const Parameters& p);

// The parameters as the manifest's "parameters" object holds them, and
// back; davn::Error (through nlohmann) on a missing key.
nlohmann::json parameters_json(const Parameters& p);
Parameters parameters_from_json(const nlohmann::json& j);

// Everything a run's recording depends on: two runs with equal inputs give
// the same FCD (SUMO is deterministic for a seed).
struct RunInputs {
    Parameters parameters;
    std::string sumo_version;     // "Eclipse SUMO sumo Version 1.15.0"
    std::string scenario_sha256;  // scenario_hash() of the scenario folder
};

// The content address of a run: sha256 of its inputs (docs/TRAFFIC.md),
// recorded as the manifest's "job".
std::string job_key(const RunInputs& inputs);

// The run's inputs as the traffic_* attributes of traces and datasets, in
// the order they are written: f(name, value) for each parameter, then the
// SUMO version and the scenario hash.
template <class F, class... R> void for_each_run_attribute(F&& f, R&&... r) {
    for_each_parameter([&](const ParameterInfo& p, auto&... v) { f(attribute_name(p), v...); }, r.parameters...);
    f(std::string("traffic_sumo_version"), r.sumo_version...);
    f(std::string("traffic_scenario_sha256"), r.scenario_sha256...);
}

} // namespace davn::traffic
