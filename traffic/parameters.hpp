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
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace davn::traffic {

// How a scenario's vehicles come about: one kind per scenario
// (scenario.toml's demand.kind), each with a parameter of its own.
enum class Demand : unsigned {
    density = 1,  // N = density x the loop's length, placed on a closed loop at t = 0 (the ring)
    scale = 2,    // the scenario's own routes and flows, scaled (SUMO's --scale)
    rate = 4,     // trips entering at a rate, made by randomTrips.py with the run's seed
};
inline constexpr unsigned every_demand = 7;
std::string_view to_string(Demand d) noexcept;  // "density" | "scale" | "rate"

// What a run simulates; the defaults are the report's mix (D2). Durations
// are whole milliseconds, written as seconds wherever people read or type
// them. Only the members of the run's demand kind mean anything
// (applies()); the others keep their defaults.
struct Parameters {
    Demand demand = Demand::density;
    double density_veh_per_km = 0.0;
    double scale = 1.0;
    double rate_veh_per_h = 0.0;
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
    bool required = false;       // davn traffic and sweeps must give it where it applies: no default
    unsigned demands = every_demand;  // the Demand kinds it applies to
};

// Whether a parameter means anything for a run of demand kind `d`.
constexpr bool applies(const ParameterInfo& p, Demand d) noexcept {
    return (p.demands & static_cast<unsigned>(d)) != 0;
}

// A parameter whose value is a T: its names and its check, the rule a value
// breaks (nothing when it is fine). Rules over two parameters are check()'s.
template <class T> struct Parameter : ParameterInfo {
    std::optional<std::string> (*rule)(T value) = nullptr;
};

namespace detail {
std::optional<std::string> density_rule(double v);
std::optional<std::string> scale_rule(double v);
std::optional<std::string> rate_rule(double v);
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
     "vehicles per km of road, all lanes together (a scenario whose demand is by density)", true,
     static_cast<unsigned>(Demand::density)},
    &detail::density_rule};
inline constexpr Parameter<double> scale{
    {"scale", "scales", "scale", "scale", "x", "scale", "1",
     "factor on the scenario's own routes and flows, SUMO's --scale (a scenario whose demand is its routes)", false,
     static_cast<unsigned>(Demand::scale)},
    &detail::scale_rule};
inline constexpr Parameter<double> rate{
    {"rate", "rates", "rate_veh_per_h", "rate", "r", "veh/h", "veh/h",
     "vehicles per hour entering the network, as trips made by randomTrips.py (a scenario without routes)", true,
     static_cast<unsigned>(Demand::rate)},
    &detail::rate_rule};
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
     "share of aggressive drivers (demand by density or rate)", false,
     static_cast<unsigned>(Demand::density) | static_cast<unsigned>(Demand::rate)},
    &detail::share_rule};
inline constexpr Parameter<double> emergency{
    {"emergency", "emergency", "emergency_share", "emergency", "e", "emergency", "1",
     "share of emergency vehicles (demand by density or rate)", false,
     static_cast<unsigned>(Demand::density) | static_cast<unsigned>(Demand::rate)},
    &detail::share_rule};
// clang-format on
} // namespace parameter

// Calls f(parameter, p.member...) for every parameter, in the table's order,
// with the same member of each argument: for_each_parameter(f, a, b) pairs
// a.seed with b.seed.
template <class F, class... P> constexpr void for_each_parameter(F&& f, P&&... p) {
    f(parameter::density, p.density_veh_per_km...);
    f(parameter::scale, p.scale...);
    f(parameter::rate, p.rate_veh_per_h...);
    f(parameter::seed, p.seed...);
    f(parameter::duration, p.duration_ms...);
    f(parameter::warmup, p.warmup_ms...);
    f(parameter::aggressive, p.aggressive_share...);
    f(parameter::emergency, p.emergency_share...);
}

// for_each_parameter over the parameters of p's demand kind only: what a
// run of p records, prints and is keyed by.
template <class F, class P> constexpr void for_each_parameter_of(F&& f, P&& p) {
    const Demand d = p.demand;
    for_each_parameter(
        [&](const auto& info, auto& v) {
            if (applies(info, d)) f(info, v);
        },
        p);
}

// The parameter that gives a demand kind its amount: density, scale or rate.
const ParameterInfo& demand_parameter(Demand d) noexcept;

// The amount of p's demand (its density, scale or rate), and as people
// read it: "25 veh/km", "scale 2", "600 veh/h".
double demand_amount(const Parameters& p) noexcept;
std::string demand_text(const Parameters& p);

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
// 3600.1 s: must be a positive multiple of the 0.4 s step". Only the
// parameters of p's demand kind are checked.
void validate(const Parameters& p);

// The flags of `davn traffic` that make a run of `p`: "--density", "25",
// "--seed", "1", ... in the table's order. The one way sweeps, verify and
// release records write a run's command.
std::vector<std::string> command_args(const Parameters& p);

// The parameters of p's demand kind as (index_key, value_text) pairs, in
// the table's order: what a sweep's index and a score row list for a run.
std::vector<std::pair<std::string, std::string>> index_parameters(const Parameters& p);

// A run's short name, as releases and benchmarks name files: the demand's
// amount (a density with three digits before the point) and the seed
// always, the parameters named in `varying` (by name) only; the scenario's
// name first when "scenario" is among them (highway-x1-s1, d075-s1-w60).
std::string run_label(const Parameters& p, const std::set<std::string>& varying, const std::string& scenario = {});

// The parameters of p's demand kind as the manifest's "parameters" object
// holds them, and back (the kind is the one whose parameter is present;
// density when none is); davn::Error (through nlohmann) on a missing key.
nlohmann::json parameters_json(const Parameters& p);
Parameters parameters_from_json(const nlohmann::json& j);

// Everything a run's recording depends on: two runs with equal inputs give
// the same FCD (SUMO is deterministic for a seed).
struct RunInputs {
    Parameters parameters;
    std::string sumo_version;     // "Eclipse SUMO sumo Version 1.15.0"
    std::string scenario_sha256;  // Scenario::sha256 of the scenario folder
    // Covered by the scenario's hash; recorded so that what follows the
    // run knows them: the scenario's name, and its replay defaults (the
    // [replay] table of scenario.toml as TOML text, "" when none).
    std::string scenario_name = "ring";
    std::string scenario_replay;
};

inline constexpr const char* scenario_name_attribute = "traffic_scenario_name";
inline constexpr const char* scenario_replay_attribute = "traffic_scenario_replay";

// The content address of a run: sha256 of its inputs (docs/TRAFFIC.md),
// recorded as the manifest's "job".
std::string job_key(const RunInputs& inputs);

// The run's inputs as the traffic_* attributes of traces and datasets, in
// the order they are written: f(name, value) for each parameter of the
// run's demand kind, then the SUMO version, the scenario hash, name and
// replay defaults (the last two absent from traces made before scenarios).
template <class F, class R> void for_each_run_attribute(F&& f, R&& r) {
    for_each_parameter_of([&](const ParameterInfo& p, auto& v) { f(attribute_name(p), v); }, r.parameters);
    f(std::string("traffic_sumo_version"), r.sumo_version);
    f(std::string("traffic_scenario_sha256"), r.scenario_sha256);
    f(std::string(scenario_name_attribute), r.scenario_name);
    f(std::string(scenario_replay_attribute), r.scenario_replay);
}

} // namespace davn::traffic
