// SPDX-License-Identifier: MIT
#include "pipeline/config.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/text.hpp"
#include "traffic/parameters.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <span>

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

// Which trajectories a key applies to: every one, the seeded policies'
// (D29), or a trajectory file's (D28). normalised_text writes a key only
// where it applies.
enum class Use { always, seeded, file };

struct Field {
    std::string key;
    Kind kind;
    std::function<double&(Config&)> number;
    std::function<int&(Config&)> integer;
    std::function<std::vector<double>&(Config&)> numbers;
    std::function<std::string(const Config&)> get_word;
    std::function<void(Config&, std::string_view)> set_word;
    std::span<const std::string> words;  // a word key's allowed words; empty: any text
    bool per_uav = false;                 // one entry per UAV, or one value for all
    Use use = Use::always;
};

Field number(std::string key, std::function<double&(Config&)> f) {
    return {std::move(key), Kind::number, std::move(f), {}, {}, {}, {}, {}};
}
Field integer(std::string key, std::function<int&(Config&)> f) {
    return {std::move(key), Kind::integer, {}, std::move(f), {}, {}, {}, {}};
}
Field numbers(std::string key, std::function<std::vector<double>&(Config&)> f) {
    return {std::move(key), Kind::numbers, {}, {}, std::move(f), {}, {}, {}};
}
Field per_uav(std::string key, std::function<std::vector<double>&(Config&)> f) {
    auto field = numbers(std::move(key), std::move(f));
    field.per_uav = true;
    return field;
}
Field word(std::string key, std::span<const std::string> words, std::function<std::string(const Config&)> get,
           std::function<void(Config&, std::string_view)> set) {
    return {std::move(key), Kind::word, {}, {}, {}, std::move(get), std::move(set), words};
}
Field text(std::string key, std::function<std::string&(Config&)> f) {
    auto get = [f](const Config& c) { return f(const_cast<Config&>(c)); };  // the accessors are shared with the setters
    auto set = [f](Config& c, std::string_view w) { f(c) = std::string(w); };
    return {std::move(key), Kind::word, {}, {}, {}, get, set, {}};
}
Field used(Use use, Field f) {
    f.use = use;
    return f;
}

// The one list of keys: their order is the order of normalised text.
const std::vector<Field>& fields() {
    static const std::vector<Field> all = [] {
        std::vector<Field> f;
        // clang-format off
        f.push_back(number("scenario.step_s", [](Config& c) -> double& { return c.params.scenario.step_s; }));

        f.push_back(integer("uav.count", [](Config& c) -> int& { return c.params.uav.count; }));
        f.push_back(used(Use::seeded, per_uav("uav.speeds_kmh", [](Config& c) -> std::vector<double>& { return c.params.uav.speeds_kmh; })));
        f.push_back(number("uav.range_m", [](Config& c) -> double& { return c.params.uav.range_m; }));
        f.push_back(number("uav.tx_power_w", [](Config& c) -> double& { return c.params.uav.tx_power_w; }));
        f.push_back(number("uav.weight_n", [](Config& c) -> double& { return c.params.uav.weight_n; }));

        f.push_back(word("trajectory.policy", models::policy_words(),
            [](const Config& c) { return std::string(models::to_string(c.params.trajectory.policy)); },
            [](Config& c, std::string_view w) { c.params.trajectory.policy = models::parse_policy(w); }));
        f.push_back(used(Use::file, text("trajectory.file", [](Config& c) -> std::string& { return c.params.trajectory.file; })));
        f.push_back(used(Use::file, text("trajectory.file_sha256", [](Config& c) -> std::string& { return c.params.trajectory.file_sha256; })));
        f.push_back(per_uav("trajectory.center_x_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.center_x_m; }));
        f.push_back(per_uav("trajectory.center_y_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.center_y_m; }));
        f.push_back(per_uav("trajectory.semi_axis_a_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.semi_axis_a_m; }));
        f.push_back(per_uav("trajectory.semi_axis_b_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.semi_axis_b_m; }));
        f.push_back(per_uav("trajectory.rotation_deg", [](Config& c) -> std::vector<double>& { return c.params.trajectory.rotation_deg; }));
        f.push_back(number("trajectory.z_min_m", [](Config& c) -> double& { return c.params.trajectory.z_min_m; }));
        f.push_back(number("trajectory.z_max_m", [](Config& c) -> double& { return c.params.trajectory.z_max_m; }));
        f.push_back(number("trajectory.z0_m", [](Config& c) -> double& { return c.params.trajectory.z0_m; }));
        f.push_back(number("trajectory.vertical_speed_kmh", [](Config& c) -> double& { return c.params.trajectory.vertical_speed_kmh; }));
        f.push_back(number("trajectory.p_up", [](Config& c) -> double& { return c.params.trajectory.p_up; }));
        f.push_back(per_uav("trajectory.hover_x_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.hover_x_m; }));
        f.push_back(per_uav("trajectory.hover_y_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.hover_y_m; }));
        f.push_back(number("trajectory.hover_ring_radius_m", [](Config& c) -> double& { return c.params.trajectory.hover_ring_radius_m; }));
        f.push_back(numbers("trajectory.waypoint_box_m", [](Config& c) -> std::vector<double>& { return c.params.trajectory.waypoint_box_m; }));
        f.push_back(number("trajectory.pause_max_s", [](Config& c) -> double& { return c.params.trajectory.pause_max_s; }));
        // The seeded policies' keys: every [trajectory] key but the policy and the file's.
        for (auto& field : f)
            if (field.key.starts_with("trajectory.") && field.use == Use::always && field.key != "trajectory.policy")
                field.use = Use::seeded;

        f.push_back(number("channel.carrier_frequency_hz", [](Config& c) -> double& { return c.params.channel.carrier_frequency_hz; }));
        f.push_back(number("channel.speed_of_light_mps", [](Config& c) -> double& { return c.params.channel.speed_of_light_mps; }));
        f.push_back(number("channel.los_a", [](Config& c) -> double& { return c.params.channel.los_a; }));
        f.push_back(number("channel.los_b", [](Config& c) -> double& { return c.params.channel.los_b; }));
        f.push_back(number("channel.eta_los_db", [](Config& c) -> double& { return c.params.channel.eta_los_db; }));
        f.push_back(number("channel.eta_nlos_db", [](Config& c) -> double& { return c.params.channel.eta_nlos_db; }));
        f.push_back(number("channel.eta_d2d_db", [](Config& c) -> double& { return c.params.channel.eta_d2d_db; }));
        f.push_back(number("channel.noise_density_dbm_per_hz", [](Config& c) -> double& { return c.params.channel.noise_density_dbm_per_hz; }));
        f.push_back(number("channel.bandwidth_hz", [](Config& c) -> double& { return c.params.channel.bandwidth_hz; }));
        f.push_back(word("channel.interference", models::interference_words(),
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

        f.push_back(word("queue.discipline", models::queue_discipline_words(),
            [](const Config& c) { return std::string(models::to_string(c.params.queue.discipline)); },
            [](Config& c, std::string_view w) { c.params.queue.discipline = models::parse_queue_discipline(w); }));
        f.push_back(word("queue.service", models::service_model_words(),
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

// Whether a key is part of a config's effective text (Use).
bool applies(const Config& c, const Field& f) {
    const bool from_file = c.params.trajectory.policy == models::Policy::file;
    return f.use == Use::always || (f.use == Use::file) == from_file;
}

// Where values come from, for messages and the exit status.
struct Origin {
    std::string name;          // the file, or the place of a value given alone
    bool command_line = false; // --set: a usage error (exit 2); else a file's (exit 1)
    bool alone = false;        // a value given alone ("--set k=v", a sweep's grid): `name` is its place

    std::string at(const toml::source_region& r) const {
        return alone ? name : file_place(name, r.begin.line, r.begin.column);
    }
};

[[noreturn]] void fail(bool command_line, const std::string& message) {
    if (command_line) throw UsageError(message);
    throw Error(message);
}

const Config::Setting* setting(const Config& c, std::string_view key) {
    for (const auto& s : c.set_at) {
        if (s.key == key) return &s;
    }
    return nullptr;
}

void note_set(Config& c, std::string_view key, std::string where, bool command_line, bool one_value) {
    std::erase_if(c.set_at, [&](const auto& e) { return e.key == key; });
    c.set_at.push_back({std::string(key), std::move(where), command_line, one_value});
}

// A config written before uav.count has U from the length of
// uav.speeds_kmh given as a list, as it had then.
bool count_from_speeds(const Config& c) {
    const auto* speeds = setting(c, "uav.speeds_kmh");
    return setting(c, "uav.count") == nullptr && speeds != nullptr && !speeds->one_value;
}

// After every change: U, and each per-UAV list given as one value holding
// it for each of the U UAVs (in whatever order count and lists were set).
void settle(Config& c) {
    auto& count = c.params.uav.count;
    if (count_from_speeds(c)) {
        count = static_cast<int>(std::min<std::size_t>(c.params.uav.speeds_kmh.size(), models::max_uavs + 1));
    } else if (setting(c, "uav.count") == nullptr) {
        count = models::UavParams{}.count;
    }
    if (count < 1 || static_cast<std::size_t>(count) > models::max_uavs) return;  // validate() names it
    for (const auto& f : fields()) {
        const auto* s = f.per_uav ? setting(c, f.key) : nullptr;
        if (s != nullptr && s->one_value) {
            auto& v = f.numbers(c);
            v.assign(static_cast<std::size_t>(count), v.front());
        }
    }
}

// "HEAD at PLACE: RULE" for a key, as a usage error when the command line set it.
[[noreturn]] void tell(const Config& c, std::string_view key, std::string_view head, std::string_view rule,
                       std::string_view tail = {}) {
    const auto* s = setting(c, key);
    fail(s != nullptr && s->command_line, s != nullptr ? fmt::format("{} at {}: {}{}", head, s->place, rule, tail)
                                                       : fmt::format("{}: {}{}", head, rule, tail));
}

// The table names of the keys ("uav", "channel", ...).
std::vector<std::string> table_names() {
    std::vector<std::string> names;
    for (const auto& f : fields()) {
        const auto t = f.key.substr(0, f.key.find('.'));
        if (std::find(names.begin(), names.end(), t) == names.end()) names.push_back(t);
    }
    return names;
}

// `what` is "'[traffic]'" itself, or a key in it.
[[noreturn]] void traffic_table(std::string_view what, const std::string& where, const Origin& o) {
    fail(o.command_line,
         fmt::format("{} at {} {} the traffic stage's table: a replay config has no traffic parameters; they belong "
                     "to 'davn traffic' or a sweep's [traffic], and a dataset takes them from its trace",
                     what, where, what.starts_with("'[") ? "is" : "is in [traffic],"));
}

// The key as the config knows it; an error naming `where` for a key of the
// traffic stage or an unknown one (with the nearest known key).
const Field& require_field(std::string_view key, const Origin& o, const std::string& where) {
    if (const auto* f = find_field(key)) {
        return *f;
    }
    if (const auto home = traffic_parameter_home(key)) {
        fail(o.command_line, fmt::format("'{}' at {} is a traffic parameter, not a replay one: it belongs to {}; a "
                                         "dataset takes it from its trace",
                                         key, where, *home));
    }
    if (key == "traffic") traffic_table("'[traffic]'", where, o);
    if (key.starts_with("traffic.")) traffic_table(fmt::format("'{}'", key), where, o);
    const auto keys = config_keys();
    fail(o.command_line, fmt::format("unknown config key '{}' at {}{}", key, where, did_you_mean(key, keys)));
}

// An empty table holds no key, but its name must be one.
void check_empty_table(const std::string& key, const std::string& where, const Origin& o) {
    const auto tables = table_names();
    if (std::find(tables.begin(), tables.end(), key) != tables.end()) return;
    if (key == "traffic") traffic_table("'[traffic]'", where, o);
    if (key.starts_with("traffic.")) traffic_table(fmt::format("'[{}]'", key), where, o);
    fail(o.command_line, fmt::format("unknown config table '[{}]' at {}{}", key, where, did_you_mean(key, tables)));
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

[[noreturn]] void wrong_type(std::string_view key, std::string_view expected, const toml::node& n, const Origin& o) {
    fail(o.command_line, fmt::format("wrong type for '{}' at {}: expected {}, got {}", key, o.at(n.source()), expected,
                                     node_kind(n)));
}

double as_number(std::string_view key, const toml::node& n, const Origin& o) {
    if (auto v = n.as_floating_point()) return v->get();
    if (auto v = n.as_integer()) return static_cast<double>(v->get());  // an integer is accepted as a float
    wrong_type(key, "a number", n, o);
}

// Sets one key from its node; true when a per-UAV list was given as one value.
bool set_node(Config& c, const Field& f, const toml::node& n, const Origin& o) {
    switch (f.kind) {
    case Kind::number: f.number(c) = as_number(f.key, n, o); break;
    case Kind::integer: {
        const auto* v = n.as_integer();
        if (v == nullptr) wrong_type(f.key, "an integer", n, o);
        if (v->get() < std::numeric_limits<int>::min() || v->get() > std::numeric_limits<int>::max()) {
            fail(o.command_line,
                 fmt::format("invalid value {} for '{}' at {}: out of range", v->get(), f.key, o.at(n.source())));
        }
        f.integer(c) = static_cast<int>(v->get());
        break;
    }
    case Kind::numbers: {
        if (f.per_uav && (n.is_integer() || n.is_floating_point())) {
            f.numbers(c) = {as_number(f.key, n, o)};
            return true;
        }
        const auto* arr = n.as_array();
        if (arr == nullptr) wrong_type(f.key, f.per_uav ? "a number or a list of numbers" : "a list of numbers", n, o);
        std::vector<double> out;
        for (const auto& e : *arr) {
            out.push_back(as_number(f.key, e, o));
        }
        f.numbers(c) = std::move(out);
        break;
    }
    case Kind::word: {
        const auto* s = n.as_string();
        if (s == nullptr) wrong_type(f.key, "a string", n, o);
        const auto& w = s->get();
        if (!f.words.empty() && std::find(f.words.begin(), f.words.end(), w) == f.words.end()) {
            fail(o.command_line, fmt::format("invalid value '{}' for '{}' at {}: must be {}{}", w, f.key,
                                             o.at(n.source()), quoted_choices(f.words), did_you_mean(w, f.words)));
        }
        f.set_word(c, w);
        break;
    }
    }
    return false;
}

void set_seed(Config& c, const toml::node& n, const Origin& o) {
    const auto* v = n.as_integer();
    if (v == nullptr) wrong_type("seed", "an integer", n, o);
    if (v->get() < 0) {
        fail(o.command_line,
             fmt::format("invalid value {} for 'seed' at {}: must be >= 0", v->get(), o.at(n.source())));
    }
    c.seed = static_cast<std::uint64_t>(v->get());
}

void apply_table(Config& c, const toml::table& t, const std::string& prefix, const Origin& o) {
    for (const auto& [k, node] : t) {
        const auto key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (key == "seed") {
            set_seed(c, node, o);
            note_set(c, key, o.at(node.source()), o.command_line, false);
            continue;
        }
        if (const auto* sub = node.as_table()) {
            if (sub->empty()) check_empty_table(key, o.at(node.source()), o);
            apply_table(c, *sub, key, o);
            continue;
        }
        const auto& f = require_field(key, o, o.at(k.source()));
        const bool one_value = set_node(c, f, node, o);
        note_set(c, key, o.at(node.source()), o.command_line, one_value);
    }
}

toml::table parse_toml(std::string_view text, const Origin& o) {
    try {
        return toml::parse(text, o.name);
    } catch (const toml::parse_error& e) {
        fail(o.command_line, fmt::format("cannot parse {}: {}", o.at(e.source()), e.description()));
    }
}

void apply_value(Config& config, std::string_view key, std::string_view toml_value, const Origin& o) {
    const Field* f = key == "seed" ? nullptr : &require_field(key, o, o.name);
    const auto doc = parse_toml(fmt::format("value = {}", toml_value), o);
    const auto* node = doc.get("value");
    bool one_value = false;
    if (f == nullptr) {
        set_seed(config, *node, o);
    } else {
        one_value = set_node(config, *f, *node, o);
    }
    note_set(config, key, o.name, o.command_line, one_value);
    settle(config);
}

// A TOML basic string.
std::string toml_string(std::string_view s) {
    std::string out = "\"";
    for (const char ch : s) {
        const auto u = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (u < 0x20 || u == 0x7f) {
            out += fmt::format("\\u{:04X}", u);
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

} // namespace

Config parse_config(std::string_view toml_text, std::string_view source_name) {
    Config c;
    const Origin o{std::string(source_name)};
    apply_table(c, parse_toml(toml_text, o), "", o);
    settle(c);
    validate(c);
    return c;
}

void apply_config_text(Config& config, std::string_view toml_text, std::string_view source_name) {
    const Origin o{std::string(source_name)};
    apply_table(config, parse_toml(toml_text, o), "", o);
    settle(config);
}

Config overlay(Config base, const Config& top) {
    auto& from = const_cast<Config&>(top);  // the accessors are shared with the setters
    for (const auto& s : top.set_at) {
        if (const auto* f = find_field(s.key)) {
            switch (f->kind) {
            case Kind::number: f->number(base) = f->number(from); break;
            case Kind::integer: f->integer(base) = f->integer(from); break;
            case Kind::numbers: f->numbers(base) = f->numbers(from); break;
            case Kind::word: f->set_word(base, f->get_word(top)); break;
            }
        }
        note_set(base, s.key, s.place, s.command_line, s.one_value);
    }
    base.seed = top.seed;
    settle(base);
    return base;
}

const Config::Setting* find_setting(const Config& config, std::string_view key) { return setting(config, key); }

Config load_config(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw Error(fmt::format("cannot read config '{}': no such file", path.string()));
    }
    return parse_config(read_file(path), path.string());
}

void apply_value_text(Config& config, std::string_view key, std::string_view toml_value, std::string_view source) {
    apply_value(config, key, toml_value, Origin{std::string(source), false, true});
}

void apply_override(Config& config, std::string_view assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0) {
        throw UsageError(fmt::format("invalid --set '{}': expected key=value", assignment));
    }
    const auto key = assignment.substr(0, eq);
    auto value = std::string(assignment.substr(eq + 1));
    // A bare word ("nonpreemptive") is a string; anything TOML can read is taken as TOML.
    try {
        (void)toml::parse(fmt::format("value = {}", value));
    } catch (const toml::parse_error&) {
        value = toml_string(value);
    }
    apply_value(config, key, value, Origin{fmt::format("--set {}", assignment), true, true});
}

void validate(const Config& config) {
    try {
        models::validate(config.params);
    } catch (const models::ParamError& e) {
        // A key as it was set: "uav.speeds_kmh[2]" is set as "uav.speeds_kmh",
        // and a count taken from the speeds list by it.
        const bool derived = count_from_speeds(config);
        const auto set_as = [&](const std::string& key) {
            const auto base = key.substr(0, key.find('['));
            return derived && base == "uav.count" ? std::string("uav.speeds_kmh") : base;
        };
        const auto set_index = [&](const std::string& key) -> std::ptrdiff_t {
            const auto k = set_as(key);
            for (std::size_t i = 0; i < config.set_at.size(); ++i) {
                if (config.set_at[i].key == k) return static_cast<std::ptrdiff_t>(i);
            }
            return -1;
        };
        // The side to tell: the key the user set last of the two (a rule over
        // one key has one side); the other's place, when it was set, too.
        auto side = e.side();
        auto other = e.other();
        if (other && set_index(other->key) > set_index(side.key)) {
            std::swap(side, *other);
        }
        if (derived && side.key == "uav.count") {
            side.head = fmt::format("invalid length {} of 'uav.speeds_kmh' (the UAV count, as no 'uav.count' is given)",
                                    config.params.uav.speeds_kmh.size());
        }
        std::string tail;
        if (other && set_index(other->key) >= 0 && set_as(other->key) != set_as(side.key)) {
            tail = fmt::format(" ('{}' set at {})", set_as(other->key), setting(config, set_as(other->key))->place);
        }
        tell(config, set_as(side.key), side.head, side.rule, tail);
    }
}

void config_error(const Config& config, std::string_view key, std::string_view head, std::string_view rule) {
    tell(config, key, head, rule);
}

void fly_trajectory_file(Config& config, std::string_view file) {
    config.params.trajectory.policy = models::Policy::file;
    note_set(config, "trajectory.policy", fmt::format("--trajectories {}", file), true, false);
}

void record_trajectory_file(Config& config, std::string_view name, std::string_view sha256, std::size_t uavs) {
    auto& t = config.params.trajectory;
    if (!t.file_sha256.empty() && t.file_sha256 != sha256) {
        tell(config, "trajectory.file_sha256", "invalid trajectory file for 'trajectory.file_sha256'",
             fmt::format("'{}' has sha256 {}, the config names the file of {}", name, sha256, t.file_sha256));
    }
    auto& count = config.params.uav.count;
    if (setting(config, "uav.count") != nullptr && static_cast<std::size_t>(count) != uavs) {
        tell(config, "uav.count", fmt::format("invalid value {} for 'uav.count'", count),
             fmt::format("the trajectory file '{}' has {} UAVs", name, uavs));
    }
    t.policy = models::Policy::file;
    t.file = std::string(name);
    t.file_sha256 = std::string(sha256);
    count = static_cast<int>(uavs);
    // Later messages name where the file was given, as the policy's place.
    const auto* policy = setting(config, "trajectory.policy");
    const auto where = policy != nullptr ? policy->place : fmt::format("trajectory file '{}'", name);
    const bool command_line = policy != nullptr && policy->command_line;
    for (const char* key : {"uav.count", "trajectory.file", "trajectory.file_sha256"}) {
        note_set(config, key, where, command_line, false);
    }
}

namespace {

// Replay keys of the traffic that left the replay config (D1, D2).
struct FormerKey {
    std::string_view key;
    std::string_view parameter;  // a traffic parameter's name, or empty: the road, the scenario's
};
constexpr FormerKey former_traffic_keys[] = {
    {"scenario.aggressive_share", "aggressive"},
    {"scenario.emergency_share", "emergency"},
    {"scenario.densities_veh_per_km", "density"},
    {"scenario.ring_radius_m", ""},
    {"scenario.lanes", ""},
    {"scenario.speed_limit_kmh", ""},
};

} // namespace

std::optional<std::string> traffic_parameter_home(std::string_view key) {
    std::string_view name;
    for (const auto& f : former_traffic_keys) {
        if (key == f.key) {
            if (f.parameter.empty()) return "the scenario files (data/scenarios/ring, 'davn traffic --scenario')";
            name = f.parameter;
        }
    }
    if (name.empty() && key.starts_with("traffic.")) name = key.substr(8);
    for (const auto& p : traffic::parameter_infos()) {
        if (name == p.name || name == p.sweep_key) {
            return fmt::format("'davn traffic --{}' or a sweep's [traffic] {}", p.name, p.sweep_key);
        }
    }
    return std::nullopt;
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
        return {};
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
    case Kind::word: return toml_string(f->get_word(config));
    }
    return {};
}

namespace {

std::string text_of(const Config& config, bool set_keys_only) {
    std::string out = fmt::format("seed = {}\n", config.seed);
    std::string table;
    for (const auto& f : fields()) {
        if (!applies(config, f)) continue;
        if (set_keys_only && find_setting(config, f.key) == nullptr) continue;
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

} // namespace

std::string normalised_text(const Config& config) { return text_of(config, false); }
std::string set_keys_text(const Config& config) { return text_of(config, true); }

} // namespace davn::pipeline
