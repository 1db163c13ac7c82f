// SPDX-License-Identifier: MIT
#include "traffic/parameters.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "traffic/scenario.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>

namespace davn::traffic {

namespace detail {

std::optional<std::string> density_rule(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return "must be a number above 0";
    return std::nullopt;
}

std::optional<std::string> scale_rule(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return "must be a number above 0";
    return std::nullopt;
}

std::optional<std::string> rate_rule(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return "must be a number above 0";
    return std::nullopt;
}

std::optional<std::string> seed_rule(std::uint64_t v) {
    // SUMO's --seed is an int: it ignores larger values and runs with its default seed.
    if (v > 2147483647u) return "SUMO takes seeds from 0 to 2147483647";
    return std::nullopt;
}

std::optional<std::string> duration_rule(std::int64_t ms) {
    if (ms <= 0 || ms % step_ms != 0)
        return fmt::format("must be a positive multiple of the {} s step", seconds_text(step_ms));
    return std::nullopt;
}

std::optional<std::string> warmup_rule(std::int64_t ms) {
    if (ms < 0 || ms % step_ms != 0)
        return fmt::format("must be a non-negative multiple of the {} s step", seconds_text(step_ms));
    return std::nullopt;
}

std::optional<std::string> share_rule(double v) {
    if (!(v >= 0.0 && v <= 1.0)) return "must lie in [0, 1]";
    return std::nullopt;
}

} // namespace detail

std::string_view to_string(Demand d) noexcept {
    switch (d) {
    case Demand::density: return "density";
    case Demand::scale: return "scale";
    case Demand::rate: return "rate";
    }
    return "density";
}

const ParameterInfo& demand_parameter(Demand d) noexcept {
    switch (d) {
    case Demand::density: return parameter::density;
    case Demand::scale: return parameter::scale;
    case Demand::rate: return parameter::rate;
    }
    return parameter::density;
}

double demand_amount(const Parameters& p) noexcept {
    switch (p.demand) {
    case Demand::density: return p.density_veh_per_km;
    case Demand::scale: return p.scale;
    case Demand::rate: return p.rate_veh_per_h;
    }
    return p.density_veh_per_km;
}

std::string demand_text(const Parameters& p) {
    const auto v = value_text(demand_amount(p));
    return p.demand == Demand::scale ? "scale " + v : fmt::format("{} {}", v, demand_parameter(p.demand).unit);
}

std::vector<ParameterInfo> parameter_infos() {
    std::vector<ParameterInfo> out;
    Parameters p;
    for_each_parameter([&](const ParameterInfo& info, const auto&) { out.push_back(info); }, p);
    return out;
}

const ParameterInfo* find_parameter_by_sweep_key(std::string_view key) {
    const ParameterInfo* found = nullptr;
    Parameters p;
    for_each_parameter(
        [&](const ParameterInfo& info, const auto&) {
            if (info.sweep_key == key) found = &info;
        },
        p);
    return found;
}

std::string value_text(double v) { return fmt::format("{}", v); }
std::string value_text(std::uint64_t v) { return fmt::format("{}", v); }
std::string value_text(std::int64_t ms) { return seconds_text(ms); }

namespace {

UsageError bad_value(const ParameterInfo& p, std::string_view text, std::string_view why) {
    return UsageError(fmt::format("invalid --{} '{}': {}", p.name, text, why));
}

// All of `text` read by from_chars, or nothing.
template <class T> std::optional<T> whole_text(std::string_view text) {
    T v{};
    const auto* end = text.data() + text.size();
    const auto [at, ec] = std::from_chars(text.data(), end, v);
    if (ec != std::errc() || at != end) return std::nullopt;
    return v;
}

} // namespace

void parse_value(const ParameterInfo& p, std::string_view text, double& out) {
    const auto t = trim(text);
    if (const auto v = whole_text<double>(t)) {
        out = *v;
        return;
    }
    throw bad_value(p, text, "expected a number");
}

void parse_value(const ParameterInfo& p, std::string_view text, std::uint64_t& out) {
    const auto t = trim(text);
    if (const auto v = whole_text<std::uint64_t>(t)) {
        out = *v;
        return;
    }
    throw bad_value(p, text, "expected a whole number >= 0");
}

void parse_value(const ParameterInfo& p, std::string_view text, std::int64_t& out) {
    out = parse_seconds_ms(text, fmt::format("--{}", p.name));
}

std::string attribute_name(const ParameterInfo& p) { return fmt::format("traffic_{}", p.json_key); }

std::optional<Problem> check(const Parameters& p) {
    std::optional<Problem> problem;
    for_each_parameter_of(
        [&]<class T>(const Parameter<T>& info, const T& v) {
            if (problem) return;
            if (auto rule = info.rule(v)) {
                // A duration's text names its unit: "3600.1 s".
                auto text = value_text(v);
                if constexpr (std::is_same_v<T, std::int64_t>) text += " s";
                problem = Problem{&info, std::move(text), std::move(*rule)};
            }
        },
        p);
    if (!problem && applies(parameter::aggressive, p.demand) && p.aggressive_share + p.emergency_share > 1.0) {
        problem = Problem{&parameter::aggressive, value_text(p.aggressive_share), "the shares sum above 1",
                          &parameter::emergency, value_text(p.emergency_share)};
    }
    return problem;
}

void validate(const Parameters& p) {
    if (const auto problem = check(p)) {
        const auto& q = *problem;
        throw UsageError(q.other == nullptr
                             ? fmt::format("invalid --{} {}: {}", q.parameter->name, q.value, q.rule)
                             : fmt::format("invalid --{} {} with --{} {}: {}", q.parameter->name, q.value,
                                           q.other->name, q.other_value, q.rule));
    }
}

std::vector<std::string> command_args(const Parameters& p) {
    std::vector<std::string> args;
    for_each_parameter_of(
        [&](const ParameterInfo& info, const auto& v) {
            args.push_back(fmt::format("--{}", info.name));
            args.push_back(value_text(v));
        },
        p);
    return args;
}

std::vector<std::pair<std::string, std::string>> index_parameters(const Parameters& p) {
    std::vector<std::pair<std::string, std::string>> out;
    for_each_parameter_of([&](const ParameterInfo& info, const auto& v) { out.emplace_back(info.index_key, value_text(v)); },
                          p);
    return out;
}

std::string run_label(const Parameters& p, const std::set<std::string>& varying, const std::string& scenario) {
    std::string label = varying.contains("scenario") && !scenario.empty() ? slug(scenario) : "";
    for_each_parameter_of(
        [&]<class T>(const ParameterInfo& info, const T& v) {
            const bool always = &info == &demand_parameter(p.demand) || &info == &parameter::seed;
            if (!always && !varying.contains(std::string(info.name))) return;
            auto text = value_text(v);
            if constexpr (std::is_same_v<T, double>) {
                if (&info == &parameter::density && v == std::floor(v) && v < 1000)
                    text = fmt::format("{:03}", static_cast<int>(v));
            }
            label += fmt::format("{}{}{}", label.empty() ? "" : "-", info.label, text);
        },
        p);
    return label;
}

nlohmann::json parameters_json(const Parameters& p) {
    auto j = nlohmann::json::object();
    for_each_parameter_of([&](const ParameterInfo& info, const auto& v) { j[std::string(info.json_key)] = v; }, p);
    return j;
}

Parameters parameters_from_json(const nlohmann::json& j) {
    Parameters p;
    for (const auto d : {Demand::scale, Demand::rate})
        if (j.contains(std::string(demand_parameter(d).json_key))) p.demand = d;
    for_each_parameter_of(
        [&]<class T>(const ParameterInfo& info, T& v) { v = j.at(std::string(info.json_key)).get<T>(); }, p);
    return p;
}

std::string job_key(const RunInputs& in) {
    // Shares and density in "%.17g" round-trip exactly; the string is the
    // key's definition (docs/TRAFFIC.md). The version names the way davn
    // turns these into SUMO inputs (routes, config): bump it when that
    // changes, so sweeps do not reuse runs made the old way.
    // v2: vehicles evenly spaced on each lane when the lanes do not divide N.
    // v3: SUMO's clock frozen; the FCD holds only the attributes ingest keeps.
    // v4: SUMO writes plain FCD into a FIFO; davn compresses it.
    // v5: a scenario of its own demand kind (scale, rate): the parameters
    // of that kind, each as "NAME VALUE". A run by density keeps v4's text.
    const auto& p = in.parameters;
    if (p.demand != Demand::density) {
        auto text = fmt::format("davn traffic job v5\nsumo {}\nscenario {}\ndemand {}\nstep_ms {}\n",
                                in.sumo_version, in.scenario_sha256, to_string(p.demand), step_ms);
        for_each_parameter_of(
            [&]<class T>(const ParameterInfo& info, const T& v) {
                if constexpr (std::is_same_v<T, double>) text += fmt::format("{} {:.17g}\n", info.name, v);
                else text += fmt::format("{} {}\n", info.name, v);
            },
            p);
        return sha256_hex(text);
    }
    const auto text = fmt::format(
        "davn traffic job v4\nsumo {}\nscenario {}\ndensity {:.17g}\nseed {}\nduration_ms {}\n"
        "warmup_ms {}\nstep_ms {}\naggressive {:.17g}\nemergency {:.17g}\n",
        in.sumo_version, in.scenario_sha256, p.density_veh_per_km, p.seed, p.duration_ms, p.warmup_ms, step_ms,
        p.aggressive_share, p.emergency_share);
    return sha256_hex(text);
}

} // namespace davn::traffic
