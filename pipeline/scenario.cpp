// SPDX-License-Identifier: MIT
#include "pipeline/scenario.hpp"

#include "common/error.hpp"
#include "pipeline/isolated.hpp"
#include "pipeline/steps.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <array>
#include <exception>
#include <variant>
#include <vector>

namespace davn::pipeline {

namespace {

std::string road_place(const TraceScenario& s) { return fmt::format("the road of '{}' (D31)", s.trace); }

// A TOML list that reads back as the same doubles (a float's text keeps its
// point, so that -0.0 stays itself).
std::string number_list(const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
        auto x = fmt::format("{}", v[i]);
        if (x.find_first_of(".ein") == std::string::npos) x += ".0";
        out += (i ? ", " : "") + x;
    }
    return out + "]";
}

// The keys that define the report's ellipses (D4); rotation_deg has a default of its own, 0.
constexpr std::array<std::string_view, 4> ellipse_keys = {"trajectory.center_x_m", "trajectory.center_y_m",
                                                          "trajectory.semi_axis_a_m", "trajectory.semi_axis_b_m"};

} // namespace

TraceScenario trace_scenario(const formats::TraceReader& trace, std::string_view name) {
    TraceScenario s;
    s.trace = std::string(name);
    if (const auto road = trace.road()) {
        s.area = road->area;
        s.has_lanes = !road->lanes.empty();
    }
    for (const auto& a : trace.info().traffic) {
        if (a.name != scenario_replay_attribute) continue;
        const auto* text = std::get_if<std::string>(&a.value);
        if (text == nullptr) {
            throw Error(fmt::format("cannot read the scenario's replay defaults of '{}': its attribute {} is not a "
                                    "string",
                                    name, scenario_replay_attribute));
        }
        s.replay_defaults = *text;
    }
    return s;
}

TraceScenario read_trace_scenario(const std::filesystem::path& trace) {
    const auto name = trace.filename().string();
    const auto r = read_isolated_json(trace, [&] {
        const auto s = trace_scenario(formats::TraceReader(trace), name);
        nlohmann::json area = nullptr;
        if (s.area) area = {s.area->x_min_m, s.area->y_min_m, s.area->x_max_m, s.area->y_max_m};
        return nlohmann::json{{"area", area}, {"has_lanes", s.has_lanes}, {"replay_defaults", s.replay_defaults}};
    });
    TraceScenario s;
    s.trace = name;
    if (const auto area = result_field<nlohmann::json>(r, "area", trace); !area.is_null()) {
        const auto v = result_field<std::vector<double>>(r, "area", trace);
        if (v.size() != 4) throw Error(fmt::format("cannot take 'area' from the reader of '{}'", trace.string()));
        s.area = Area{v[0], v[1], v[2], v[3]};
    }
    s.has_lanes = result_field<bool>(r, "has_lanes", trace);
    s.replay_defaults = result_field<std::string>(r, "replay_defaults", trace);
    return s;
}

Config scenario_config(const Config& user, const TraceScenario& s) {
    if (!s.changes_config()) return user;
    Config c;
    if (s.area) {
        // Layer 2: what the road gives (D31).
        const auto& a = *s.area;
        apply_value_text(c, "trajectory.policy", "\"hover\"", road_place(s));
        apply_value_text(c, "trajectory.waypoint_box_m", number_list({a.x_min_m, a.x_max_m, a.y_min_m, a.y_max_m}),
                         road_place(s));
    }
    if (!s.replay_defaults.empty()) {
        // Layer 3: the scenario author's.
        const auto place = fmt::format("{}:{}", s.trace, scenario_replay_attribute);
        apply_config_text(c, s.replay_defaults, place);
        if (const auto* seed = find_setting(c, "seed")) {
            throw Error(fmt::format("'seed' at {} cannot be a scenario's replay default: the dataset seed is the "
                                    "replay's (its config's seed, or --seed)",
                                    seed->place));
        }
        if (c.params.trajectory.policy == models::Policy::file) {
            throw Error(fmt::format("trajectory.policy \"file\" at {} cannot be a scenario's replay default: a "
                                    "trajectory file is the replay's (--trajectories FILE)",
                                    find_setting(c, "trajectory.policy")->place));
        }
    }
    // Layer 4: the user's.
    c = overlay(std::move(c), user);
    if (s.area && c.params.trajectory.policy == models::Policy::report) {
        std::vector<std::string_view> missing;
        for (const auto key : ellipse_keys)
            if (find_setting(c, key) == nullptr) missing.push_back(key);
        if (!missing.empty()) {
            const auto head = fmt::format("cannot fly trajectory.policy \"report\" over '{}'", s.trace);
            const auto apply = "use \"hover\", \"random-waypoint\" or \"greedy\"";
            if (missing.size() == ellipse_keys.size()) {
                config_error(c, "trajectory.policy", head,
                             fmt::format("it needs the scenario's ellipses, which this trace's scenario does not "
                                         "define: {}, or give the ellipses' trajectory.center_x_m, center_y_m, "
                                         "semi_axis_a_m and semi_axis_b_m",
                                         apply));
            }
            std::string list;
            for (std::size_t i = 0; i < missing.size(); ++i)
                list += fmt::format("{}'{}'", i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ", missing[i]);
            config_error(c, "trajectory.policy", head,
                         fmt::format("its ellipses need {} too, which neither this trace's scenario nor the config "
                                     "gives: give {}, or {}",
                                     list, missing.size() == 1 ? "it" : "them", apply));
        }
    }
    return c;
}

void validate_for_trace(const Config& user, const std::function<TraceScenario()>& read_scenario) {
    try {
        validate(user);
    } catch (const Error&) {
        const auto invalid = std::current_exception();
        TraceScenario s;
        try {
            s = read_scenario();
        } catch (const std::exception&) {
            std::rethrow_exception(invalid);  // the config's error first, as without a scenario
        }
        if (!s.changes_config()) std::rethrow_exception(invalid);
        validate(scenario_config(user, s));
    }
}

bool needs_road_hover_points(const Config& config, const TraceScenario& s) {
    const auto& t = config.params.trajectory;
    return s.area.has_value() && (t.policy == models::Policy::hover || t.policy == models::Policy::greedy) &&
           t.hover_x_m.empty() && t.hover_y_m.empty() &&
           find_setting(config, "trajectory.hover_ring_radius_m") == nullptr;
}

void set_road_hover_points(Config& config, const TraceScenario& s, const models::Points& samples) {
    if (samples.size() == 0) {
        throw Error(fmt::format("cannot place hover points over '{}': its road has no lane and it records no vehicle "
                                "position; give trajectory.hover_x_m and hover_y_m",
                                s.trace));
    }
    const auto points = models::road_hover_points(samples, models::uav_count(config.params), config.seed);
    apply_value_text(config, "trajectory.hover_x_m", number_list(points.x_m), road_place(s));
    apply_value_text(config, "trajectory.hover_y_m", number_list(points.y_m), road_place(s));
}

models::Points road_samples(const formats::TraceReader& trace) {
    const auto road = trace.road();
    if (!road) return {};
    if (!road->lanes.empty()) return models::road_sample_points(*road);
    models::VisitedCells cells(road->area);
    ingest::RecordSelection columns{};
    columns.x = columns.y = true;
    for_each_step(trace, columns, [&](std::uint64_t, const formats::TraceRecords& rec, std::size_t first, std::size_t n) {
        cells.add(std::span<const double>(rec.x).subspan(first, n), std::span<const double>(rec.y).subspan(first, n));
    });
    return cells.points();
}

bool settle_road_hover_points(Config& config, const TraceScenario& s, const formats::TraceReader& trace) {
    if (!needs_road_hover_points(config, s)) return false;
    set_road_hover_points(config, s, road_samples(trace));
    return true;
}

} // namespace davn::pipeline
