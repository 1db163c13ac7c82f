// SPDX-License-Identifier: MIT
#include "pipeline/config.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/text.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace davn::pipeline {

namespace {

using models::Params;

// A TOML float that reads back as the same double, always marked as a float.
std::string float_text(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    auto s = fmt::format("{}", v);
    if (s.find_first_of(".e") == std::string::npos) {
        s += ".0";
    }
    return s;
}

enum class Kind { number, integer, numbers, word };

struct Field {
    std::string key;
    Kind kind;
    std::function<double&(Config&)> number;
    std::function<int&(Config&)> integer;
    std::function<std::vector<double>&(Config&)> numbers;
    std::function<std::string(const Config&)> get_word;
    std::function<void(Config&, std::string_view)> set_word;
};

Field number(std::string key, std::function<double&(Config&)> f) {
    return {std::move(key), Kind::number, std::move(f), {}, {}, {}, {}};
}
Field integer(std::string key, std::function<int&(Config&)> f) {
    return {std::move(key), Kind::integer, {}, std::move(f), {}, {}, {}};
}
Field numbers(std::string key, std::function<std::vector<double>&(Config&)> f) {
    return {std::move(key), Kind::numbers, {}, {}, std::move(f), {}, {}};
}
Field word(std::string key, std::function<std::string(const Config&)> get,
           std::function<void(Config&, std::string_view)> set) {
    return {std::move(key), Kind::word, {}, {}, {}, std::move(get), std::move(set)};
}

// The one list of keys: their order is the order of normalised text.
const std::vector<Field>& fields() {
    static const std::vector<Field> all = [] {
        std::vector<Field> f;
        // clang-format off
        f.push_back(number("scenario.step_s", [](Config& c) -> double& { return c.params.scenario.step_s; }));

        f.push_back(numbers("uav.speeds_kmh", [](Config& c) -> std::vector<double>& { return c.params.uav.speeds_kmh; }));
        f.push_back(number("uav.range_m", [](Config& c) -> double& { return c.params.uav.range_m; }));
        f.push_back(number("uav.tx_power_w", [](Config& c) -> double& { return c.params.uav.tx_power_w; }));
        f.push_back(number("uav.weight_n", [](Config& c) -> double& { return c.params.uav.weight_n; }));

        f.push_back(word("trajectory.policy",
            [](const Config& c) { return std::string(models::to_string(c.params.trajectory.policy)); },
            [](Config& c, std::string_view w) { c.params.trajectory.policy = models::parse_policy(w); }));
        f.push_back(numbers("trajectory.center_x_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.center_x_m; }));
        f.push_back(numbers("trajectory.center_y_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.center_y_m; }));
        f.push_back(numbers("trajectory.semi_axis_a_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.semi_axis_a_m; }));
        f.push_back(numbers("trajectory.semi_axis_b_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.semi_axis_b_m; }));
        f.push_back(numbers("trajectory.rotation_deg", [](Config& c) -> std::vector<double>& { return c.params.trajectory.rotation_deg; }));
        f.push_back(number("trajectory.z_min_m", [](Config& c) -> double& { return c.params.trajectory.z_min_m; }));
        f.push_back(number("trajectory.z_max_m", [](Config& c) -> double& { return c.params.trajectory.z_max_m; }));
        f.push_back(number("trajectory.z0_m", [](Config& c) -> double& { return c.params.trajectory.z0_m; }));
        f.push_back(number("trajectory.vertical_speed_kmh", [](Config& c) -> double& { return c.params.trajectory.vertical_speed_kmh; }));
        f.push_back(number("trajectory.p_up", [](Config& c) -> double& { return c.params.trajectory.p_up; }));
        f.push_back(numbers("trajectory.hover_x_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.hover_x_m; }));
        f.push_back(numbers("trajectory.hover_y_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.hover_y_m; }));
        f.push_back(number("trajectory.hover_ring_radius_m", [](Config& c) -> double& { return c.params.trajectory.hover_ring_radius_m; }));
        f.push_back(numbers("trajectory.waypoint_box_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.waypoint_box_m; }));
        f.push_back(number("trajectory.pause_max_s", [](Config& c) -> double& { return c.params.trajectory.pause_max_s; }));

        f.push_back(number("channel.carrier_frequency_hz", [](Config& c) -> double& { return c.params.channel.carrier_frequency_hz; }));
        f.push_back(number("channel.speed_of_light_mps", [](Config& c) -> double& { return c.params.channel.speed_of_light_mps; }));
        f.push_back(number("channel.los_a", [](Config& c) -> double& { return c.params.channel.los_a; }));
        f.push_back(number("channel.los_b", [](Config& c) -> double& { return c.params.channel.los_b; }));
        f.push_back(number("channel.eta_los_db", [](Config& c) -> double& { return c.params.channel.eta_los_db; }));
        f.push_back(number("channel.eta_nlos_db", [](Config& c) -> double& { return c.params.channel.eta_nlos_db; }));
        f.push_back(number("channel.eta_d2d_db", [](Config& c) -> double& { return c.params.channel.eta_d2d_db; }));
        f.push_back(number("channel.noise_density_dbm_per_hz", [](Config& c) -> double& { return c.params.channel.noise_density_dbm_per_hz; }));
        f.push_back(number("channel.bandwidth_hz", [](Config& c) -> double& { return c.params.channel.bandwidth_hz; }));
        f.push_back(word("channel.interference",
            [](const Config& c) { return std::string(models::to_string(c.params.channel.interference)); },
            [](Config& c, std::string_view w) { c.params.channel.interference = models::parse_interference(w); }));
        f.push_back(number("channel.message_size_bytes", [](Config& c) -> double& { return c.params.channel.message_size_bytes; }));

        f.push_back(number("energy.p0_w", [](Config& c) -> double& { return c.params.energy.p0_w; }));
        f.push_back(number("energy.p1_w", [](Config& c) -> double& { return c.params.energy.p1_w; }));
        f.push_back(number("energy.tip_speed_mps", [](Config& c) -> double& { return c.params.energy.tip_speed_mps; }));
        f.push_back(number("energy.induced_velocity_mps", [](Config& c) -> double& { return c.params.energy.induced_velocity_mps; }));
        f.push_back(number("energy.fuselage_drag_ratio", [](Config& c) -> double& { return c.params.energy.fuselage_drag_ratio; }));
        f.push_back(number("energy.air_density_kg_m3", [](Config& c) -> double& { return c.params.energy.air_density_kg_m3; }));
        f.push_back(number("energy.rotor_solidity", [](Config& c) -> double& { return c.params.energy.rotor_solidity; }));
        f.push_back(number("energy.rotor_disc_area_m2", [](Config& c) -> double& { return c.params.energy.rotor_disc_area_m2; }));

        f.push_back(word("queue.discipline",
            [](const Config& c) { return std::string(models::to_string(c.params.queue.discipline)); },
            [](Config& c, std::string_view w) { c.params.queue.discipline = models::parse_queue_discipline(w); }));
        f.push_back(word("queue.service",
            [](const Config& c) { return std::string(models::to_string(c.params.queue.service)); },
            [](Config& c, std::string_view w) { c.params.queue.service = models::parse_service_model(w); }));
        f.push_back(number("queue.safety_rate_per_vehicle_hz", [](Config& c) -> double& { return c.params.queue.safety_rate_per_vehicle_hz; }));
        f.push_back(number("queue.state_rate_per_vehicle_hz", [](Config& c) -> double& { return c.params.queue.state_rate_per_vehicle_hz; }));
        f.push_back(number("queue.safety_size_bytes", [](Config& c) -> double& { return c.params.queue.safety_size_bytes; }));
        f.push_back(number("queue.state_size_bytes", [](Config& c) -> double& { return c.params.queue.state_size_bytes; }));
        f.push_back(integer("queue.soc_cores", [](Config& c) -> int& { return c.params.queue.soc_cores; }));
        f.push_back(number("queue.soc_clock_hz", [](Config& c) -> double& { return c.params.queue.soc_clock_hz; }));
        f.push_back(number("queue.service_rate_hz", [](Config& c) -> double& { return c.params.queue.service_rate_hz; }));

        f.push_back(number("delay.deadline_s", [](Config& c) -> double& { return c.params.delay.deadline_s; }));

        f.push_back(number("safety.leader_distance_m", [](Config& c) -> double& { return c.params.safety.leader_distance_m; }));
        f.push_back(number("safety.ttc_s", [](Config& c) -> double& { return c.params.safety.ttc_s; }));
        f.push_back(number("safety.blocking_distance_m", [](Config& c) -> double& { return c.params.safety.blocking_distance_m; }));
        // clang-format on
        return f;
    }();
    return all;
}

const Field* find_field(std::string_view key) {
    for (const auto& f : fields()) {
        if (f.key == key) {
            return &f;
        }
    }
    return nullptr;
}

// Keys that describe the traffic, not the replay: where they belong instead.
struct TrafficKey {
    const char* key;
    const char* home;
};
constexpr TrafficKey traffic_keys[] = {
    {"scenario.aggressive_share", "'davn traffic --aggressive' or a sweep's [traffic] aggressive"},
    {"scenario.emergency_share", "'davn traffic --emergency' or a sweep's [traffic] emergency"},
    {"scenario.densities_veh_per_km", "'davn traffic --density' or a sweep's [traffic] densities"},
    {"scenario.ring_radius_m", "the scenario files (data/scenarios/ring, 'davn traffic --scenario')"},
    {"scenario.lanes", "the scenario files (data/scenarios/ring, 'davn traffic --scenario')"},
    {"scenario.speed_limit_kmh", "the scenario files (data/scenarios/ring, 'davn traffic --scenario')"},
};

// The key as the config knows it; UsageError naming `where` for a key of the
// traffic stage or an unknown one (with the nearest known key).
const Field& require_field(std::string_view key, const std::string& where) {
    if (const auto* f = find_field(key)) {
        return *f;
    }
    for (const auto& t : traffic_keys) {
        if (key == t.key) {
            throw UsageError(fmt::format("'{}' at {} is a traffic parameter, not a replay one: it belongs to {}; a "
                                         "dataset takes it from its trace",
                                         key, where, t.home));
        }
    }
    const auto keys = config_keys();
    const auto near = nearest(key, keys);
    throw UsageError(fmt::format("unknown config key '{}' at {}{}", key, where,
                                 near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near)));
}

void note_set(Config& c, std::string_view key, std::string where) {
    std::erase_if(c.set_at, [&](const auto& e) { return e.first == key; });
    c.set_at.emplace_back(std::string(key), std::move(where));
}

std::string where_text(std::string_view source, const toml::source_region& r) {
    if (r.begin.line == 0) {
        return std::string(source);
    }
    return fmt::format("{}:{}:{}", source, r.begin.line, r.begin.column);
}

std::string node_kind(const toml::node& n) {
    switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "a list";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
    }
}

[[noreturn]] void wrong_type(std::string_view key, std::string_view expected, const toml::node& n,
                             std::string_view source) {
    throw UsageError(fmt::format("wrong type for '{}' at {}: expected {}, got {}", key,
                                 where_text(source, n.source()), expected, node_kind(n)));
}

double as_number(std::string_view key, const toml::node& n, std::string_view source) {
    if (auto v = n.as_floating_point()) return v->get();
    if (auto v = n.as_integer()) return static_cast<double>(v->get());  // an integer is accepted as a float
    wrong_type(key, "a number", n, source);
}

void set_node(Config& c, const Field& f, const toml::node& n, std::string_view source) {
    switch (f.kind) {
    case Kind::number: f.number(c) = as_number(f.key, n, source); break;
    case Kind::integer: {
        const auto* v = n.as_integer();
        if (v == nullptr) wrong_type(f.key, "an integer", n, source);
        if (v->get() < std::numeric_limits<int>::min() || v->get() > std::numeric_limits<int>::max()) {
            throw UsageError(fmt::format("invalid value {} for '{}' at {}: out of range", v->get(), f.key,
                                         where_text(source, n.source())));
        }
        f.integer(c) = static_cast<int>(v->get());
        break;
    }
    case Kind::numbers: {
        const auto* arr = n.as_array();
        if (arr == nullptr) wrong_type(f.key, "a list of numbers", n, source);
        std::vector<double> out;
        for (const auto& e : *arr) {
            out.push_back(as_number(f.key, e, source));
        }
        f.numbers(c) = std::move(out);
        break;
    }
    case Kind::word: {
        const auto* s = n.as_string();
        if (s == nullptr) wrong_type(f.key, "a string", n, source);
        f.set_word(c, s->get());
        break;
    }
    }
}

void set_seed(Config& c, const toml::node& n, std::string_view source) {
    const auto* v = n.as_integer();
    if (v == nullptr) wrong_type("seed", "an integer", n, source);
    if (v->get() < 0) {
        throw UsageError(fmt::format("invalid value {} for 'seed' at {}: must be >= 0", v->get(),
                                     where_text(source, n.source())));
    }
    c.seed = static_cast<std::uint64_t>(v->get());
}

void apply_table(Config& c, const toml::table& t, const std::string& prefix, std::string_view source) {
    for (const auto& [k, node] : t) {
        const auto key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (key == "seed") {
            set_seed(c, node, source);
            note_set(c, key, where_text(source, node.source()));
            continue;
        }
        if (const auto* sub = node.as_table()) {
            apply_table(c, *sub, key, source);
            continue;
        }
        const auto& f = require_field(key, where_text(source, k.source()));
        set_node(c, f, node, source);
        note_set(c, key, where_text(source, node.source()));
    }
}

toml::table parse_toml(std::string_view text, std::string_view source) {
    try {
        return toml::parse(text, source);
    } catch (const toml::parse_error& e) {
        throw UsageError(fmt::format("cannot parse {}: {}", where_text(source, e.source()), e.description()));
    }
}

} // namespace

Config parse_config(std::string_view toml_text, std::string_view source_name) {
    Config c;
    apply_table(c, parse_toml(toml_text, source_name), "", source_name);
    validate(c);
    return c;
}

Config load_config(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw UsageError(fmt::format("cannot read config '{}': no such file", path.string()));
    }
    return parse_config(read_file(path), path.string());
}

void apply_value_text(Config& config, std::string_view key, std::string_view toml_value, std::string_view source) {
    const std::string where(source);
    const Field* f = key == "seed" ? nullptr : &require_field(key, where);
    const auto doc = parse_toml(fmt::format("value = {}", toml_value), source);
    const auto* node = doc.get("value");
    if (f == nullptr) {
        set_seed(config, *node, source);
    } else {
        set_node(config, *f, *node, source);
    }
    note_set(config, key, where);
}

void validate(const Config& config) {
    try {
        models::validate(config.params);
    } catch (const models::ParamError& e) {
        // The side to tell: the key the user set last of the two (a rule over
        // one key has one side).
        const auto set_index = [&](std::string key) -> std::ptrdiff_t {
            key = key.substr(0, key.find('['));  // "uav.speeds_kmh[2]" is set as "uav.speeds_kmh"
            for (std::size_t i = 0; i < config.set_at.size(); ++i) {
                if (config.set_at[i].first == key) return static_cast<std::ptrdiff_t>(i);
            }
            return -1;
        };
        auto side = e.side();
        if (e.other() && set_index(e.other()->key) > set_index(side.key)) {
            side = *e.other();
        }
        const auto at = set_index(side.key);
        throw UsageError(at < 0 ? fmt::format("{}: {}", side.head, side.rule)
                                : fmt::format("{} at {}: {}", side.head, config.set_at[static_cast<std::size_t>(at)].second,
                                              side.rule));
    }
}

void apply_override(Config& config, std::string_view assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0) {
        throw UsageError(fmt::format("invalid --set '{}': expected key=value", assignment));
    }
    const auto key = assignment.substr(0, eq);
    auto value = std::string(assignment.substr(eq + 1));
    const auto source = fmt::format("--set {}", assignment);  // the place named in messages
    // A bare word ("nonpreemptive") is a string; anything TOML can read is taken as TOML.
    try {
        (void)toml::parse(fmt::format("value = {}", value));
    } catch (const toml::parse_error&) {
        value = fmt::format("\"{}\"", value);
    }
    apply_value_text(config, key, value, source);
}

std::vector<std::string> config_keys() {
    std::vector<std::string> keys{"seed"};
    for (const auto& f : fields()) {
        keys.push_back(f.key);
    }
    return keys;
}

std::string value_text(const Config& config, std::string_view key) {
    if (key == "seed") {
        return fmt::format("{}", config.seed);
    }
    const auto* f = find_field(key);
    if (f == nullptr) {
        throw UsageError(fmt::format("unknown config key '{}'", key));
    }
    auto& c = const_cast<Config&>(config);  // the accessors are shared with the setters
    switch (f->kind) {
    case Kind::number: return float_text(f->number(c));
    case Kind::integer: return fmt::format("{}", f->integer(c));
    case Kind::numbers: {
        std::string s = "[";
        const auto& v = f->numbers(c);
        for (std::size_t i = 0; i < v.size(); ++i) {
            s += (i ? ", " : "") + float_text(v[i]);
        }
        return s + "]";
    }
    case Kind::word: return fmt::format("\"{}\"", f->get_word(config));
    }
    return {};
}

std::string normalised_text(const Config& config) {
    std::string out = fmt::format("seed = {}\n", config.seed);
    std::string table;
    for (const auto& f : fields()) {
        const auto dot = f.key.find('.');
        const auto t = f.key.substr(0, dot);
        if (t != table) {
            table = t;
            out += fmt::format("\n[{}]\n", table);
        }
        out += fmt::format("{} = {}\n", f.key.substr(dot + 1), value_text(config, f.key));
    }
    return out;
}

} // namespace davn::pipeline
