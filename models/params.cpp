// SPDX-License-Identifier: MIT
#include "models/params.hpp"

#include "common/error.hpp"
#include "common/text.hpp"

#include <cmath>
#include <fmt/format.h>
#include <string>

namespace davn::models {
namespace {

std::string value_head(std::string_view key, double value) {
    return fmt::format("invalid value {} for '{}'", value, key);
}

[[noreturn]] void fail(std::string_view key, double value, std::string rule) {
    throw ParamError({std::string(key), value_head(key, value), std::move(rule)});
}

// A rule over two keys: `first` breaks `rule` against `second`, which breaks
// `other_rule` against `first`.
[[noreturn]] void fail2(std::string_view first, double first_value, std::string rule, std::string_view second,
                        double second_value, std::string other_rule) {
    throw ParamError({std::string(first), value_head(first, first_value), std::move(rule)},
                     ParamError::Side{std::string(second), value_head(second, second_value), std::move(other_rule)});
}

void finite(std::string_view key, double v) {
    if (!std::isfinite(v)) fail(key, v, "must be a finite number");
}
void positive(std::string_view key, double v) {
    finite(key, v);
    if (!(v > 0.0)) fail(key, v, "must be > 0");
}
void non_negative(std::string_view key, double v) {
    finite(key, v);
    if (!(v >= 0.0)) fail(key, v, "must be >= 0");
}
void unit_interval(std::string_view key, double v) {
    finite(key, v);
    if (!(v >= 0.0 && v <= 1.0)) fail(key, v, "must be in [0, 1]");
}

// A per-UAV list of the policy in use: one entry per UAV, each passing `check`.
template <class Check>
void each(std::string_view key, const std::vector<double>& v, std::size_t n, Check check) {
    if (v.size() != n)
        throw ParamError(
            {std::string(key), fmt::format("invalid length {} of '{}'", v.size(), key),
             fmt::format("must have one entry per UAV ('uav.count' = {}), or one value for all", n)},
            ParamError::Side{"uav.count", fmt::format("invalid value {} for 'uav.count'", n),
                             fmt::format("'{}' has {} entries: give it one value, or {} (one per UAV)", key, v.size(),
                                         n)});
    for (std::size_t i = 0; i < v.size(); ++i) check(fmt::format("{}[{}]", key, i), v[i]);
}

bool reads_speeds(Policy p) {
    return p == Policy::report || p == Policy::random_waypoint || p == Policy::greedy;
}

} // namespace

ParamError::ParamError(Side side, std::optional<Side> other)
    : UsageError(fmt::format("{}: {}", side.head, side.rule)), m_side(std::move(side)), m_other(std::move(other)) {}

std::size_t uav_count(const Params& p) noexcept { return p.uav.count > 0 ? static_cast<std::size_t>(p.uav.count) : 0; }

bool seeded(Policy p) noexcept { return p != Policy::file; }

void validate(const Params& p) {
    positive("scenario.step_s", p.scenario.step_s);

    const auto& u = p.uav;
    const auto& t = p.trajectory;
    if (u.count < 1 || static_cast<std::size_t>(u.count) > max_uavs)
        fail("uav.count", u.count, fmt::format("must be in [1, {}]", max_uavs));
    const auto n = uav_count(p);
    // The per-UAV lists of the policy in use (a config may carry the others'
    // at another length).
    if (reads_speeds(t.policy)) each("uav.speeds_kmh", u.speeds_kmh, n, non_negative);
    positive("uav.range_m", u.range_m);
    positive("uav.tx_power_w", u.tx_power_w);
    non_negative("uav.weight_n", u.weight_n);

    if (t.policy == Policy::report) {
        each("trajectory.center_x_m", t.center_x_m, n, finite);
        each("trajectory.center_y_m", t.center_y_m, n, finite);
        each("trajectory.semi_axis_a_m", t.semi_axis_a_m, n, positive);
        each("trajectory.semi_axis_b_m", t.semi_axis_b_m, n, positive);
        each("trajectory.rotation_deg", t.rotation_deg, n, finite);
    }
    positive("trajectory.z_min_m", t.z_min_m); // z > 0 keeps every link distance > 0
    positive("trajectory.z_max_m", t.z_max_m);
    if (t.z_max_m < t.z_min_m)
        fail2("trajectory.z_max_m", t.z_max_m, fmt::format("must be >= 'trajectory.z_min_m' ({})", t.z_min_m),
              "trajectory.z_min_m", t.z_min_m, fmt::format("must be <= 'trajectory.z_max_m' ({})", t.z_max_m));
    finite("trajectory.z0_m", t.z0_m);
    const auto z0_rule = fmt::format("must lie in ['trajectory.z_min_m', 'trajectory.z_max_m'] = [{}, {}]", t.z_min_m,
                                     t.z_max_m);
    if (t.z0_m < t.z_min_m)
        fail2("trajectory.z0_m", t.z0_m, z0_rule, "trajectory.z_min_m", t.z_min_m,
              fmt::format("must be <= 'trajectory.z0_m' ({})", t.z0_m));
    if (t.z0_m > t.z_max_m)
        fail2("trajectory.z0_m", t.z0_m, z0_rule, "trajectory.z_max_m", t.z_max_m,
              fmt::format("must be >= 'trajectory.z0_m' ({})", t.z0_m));
    non_negative("trajectory.vertical_speed_kmh", t.vertical_speed_kmh);
    unit_interval("trajectory.p_up", t.p_up);
    if (t.policy == Policy::hover || t.policy == Policy::greedy) {
        if (!t.hover_x_m.empty() || !t.hover_y_m.empty()) {
            each("trajectory.hover_x_m", t.hover_x_m, n, finite);
            each("trajectory.hover_y_m", t.hover_y_m, n, finite);
        }
        positive("trajectory.hover_ring_radius_m", t.hover_ring_radius_m);
    }
    if (t.waypoint_box_m.size() != 4)
        throw ParamError({"trajectory.waypoint_box_m",
                          fmt::format("invalid length {} of 'trajectory.waypoint_box_m'", t.waypoint_box_m.size()),
                          "must be [x_min, x_max, y_min, y_max]"});
    for (std::size_t i = 0; i < 4; ++i) finite(fmt::format("trajectory.waypoint_box_m[{}]", i), t.waypoint_box_m[i]);
    // A flat box is one: the area of a straight road (D31) has no height.
    if (!(t.waypoint_box_m[0] <= t.waypoint_box_m[1]) || !(t.waypoint_box_m[2] <= t.waypoint_box_m[3]))
        throw ParamError({"trajectory.waypoint_box_m", "invalid value of 'trajectory.waypoint_box_m'",
                          "must be [x_min, x_max, y_min, y_max] with x_min <= x_max and y_min <= y_max"});
    non_negative("trajectory.pause_max_s", t.pause_max_s);
    if (seeded(t.policy)) {
        for (const auto& [key, value] : {std::pair{"trajectory.file", &t.file}, {"trajectory.file_sha256", &t.file_sha256}})
            if (!value->empty())
                throw ParamError({key, fmt::format("invalid value '{}' for '{}'", *value, key),
                                  "applies to trajectory.policy \"file\" only"});
    }
    if (!t.file_sha256.empty() && (t.file_sha256.size() != 64 || t.file_sha256.find_first_not_of(
                                                                     "0123456789abcdef") != std::string::npos))
        throw ParamError({"trajectory.file_sha256",
                          fmt::format("invalid value '{}' for 'trajectory.file_sha256'", t.file_sha256),
                          "must be 64 lower-case hex digits (sha256sum's)"});

    const auto& c = p.channel;
    positive("channel.carrier_frequency_hz", c.carrier_frequency_hz);
    positive("channel.speed_of_light_mps", c.speed_of_light_mps);
    positive("channel.los_a", c.los_a);
    positive("channel.los_b", c.los_b);
    finite("channel.eta_los_db", c.eta_los_db);
    finite("channel.eta_nlos_db", c.eta_nlos_db);
    finite("channel.eta_d2d_db", c.eta_d2d_db);
    finite("channel.noise_density_dbm_per_hz", c.noise_density_dbm_per_hz);
    positive("channel.bandwidth_hz", c.bandwidth_hz);
    positive("channel.message_size_bytes", c.message_size_bytes);

    const auto& e = p.energy;
    non_negative("energy.p0_w", e.p0_w);
    non_negative("energy.p1_w", e.p1_w);
    positive("energy.tip_speed_mps", e.tip_speed_mps);
    positive("energy.induced_velocity_mps", e.induced_velocity_mps);
    non_negative("energy.fuselage_drag_ratio", e.fuselage_drag_ratio);
    positive("energy.air_density_kg_m3", e.air_density_kg_m3);
    non_negative("energy.rotor_solidity", e.rotor_solidity);
    positive("energy.rotor_disc_area_m2", e.rotor_disc_area_m2);

    const auto& q = p.queue;
    non_negative("queue.safety_rate_per_vehicle_hz", q.safety_rate_per_vehicle_hz);
    non_negative("queue.state_rate_per_vehicle_hz", q.state_rate_per_vehicle_hz);
    if (q.safety_rate_per_vehicle_hz + q.state_rate_per_vehicle_hz <= 0.0)
        fail2("queue.state_rate_per_vehicle_hz", q.state_rate_per_vehicle_hz,
              "must be > 0 when 'queue.safety_rate_per_vehicle_hz' is 0", "queue.safety_rate_per_vehicle_hz",
              q.safety_rate_per_vehicle_hz, "must be > 0 when 'queue.state_rate_per_vehicle_hz' is 0");
    positive("queue.safety_size_bytes", q.safety_size_bytes);
    positive("queue.state_size_bytes", q.state_size_bytes);
    if (q.soc_cores < 1) fail("queue.soc_cores", q.soc_cores, "must be >= 1");
    positive("queue.soc_clock_hz", q.soc_clock_hz);
    positive("queue.service_rate_hz", q.service_rate_hz);

    positive("delay.deadline_s", p.delay.deadline_s);

    positive("safety.leader_distance_m", p.safety.leader_distance_m);
    positive("safety.ttc_s", p.safety.ttc_s);
    positive("safety.blocking_distance_m", p.safety.blocking_distance_m);
}

std::string_view to_string(Interference v) noexcept {
    return v == Interference::all ? "all" : "none";
}
std::string_view to_string(QueueDiscipline v) noexcept {
    return v == QueueDiscipline::preemptive ? "preemptive" : "nonpreemptive";
}
std::string_view to_string(ServiceModel v) noexcept {
    return v == ServiceModel::soc ? "soc" : "rate";
}
std::string_view to_string(Policy v) noexcept {
    switch (v) {
    case Policy::report: return "report";
    case Policy::hover: return "hover";
    case Policy::random_waypoint: return "random-waypoint";
    case Policy::greedy: return "greedy";
    case Policy::file: return "file";
    }
    return "report";
}

std::span<const std::string> interference_words() noexcept {
    static const std::vector<std::string> w{"all", "none"};
    return w;
}
std::span<const std::string> queue_discipline_words() noexcept {
    static const std::vector<std::string> w{"preemptive", "nonpreemptive"};
    return w;
}
std::span<const std::string> service_model_words() noexcept {
    static const std::vector<std::string> w{"soc", "rate"};
    return w;
}
std::span<const std::string> policy_words() noexcept {
    static const std::vector<std::string> w{"report", "hover", "random-waypoint", "greedy", "file"};
    return w;
}

namespace {

[[noreturn]] void bad_word(std::string_view word, std::string_view key, std::span<const std::string> words) {
    throw UsageError(fmt::format("invalid value '{}' for '{}': must be {}", word, key, quoted_choices(words)));
}

} // namespace

Interference parse_interference(std::string_view word, std::string_view key) {
    if (word == "all") return Interference::all;
    if (word == "none") return Interference::none;
    bad_word(word, key, interference_words());
}
QueueDiscipline parse_queue_discipline(std::string_view word, std::string_view key) {
    if (word == "preemptive") return QueueDiscipline::preemptive;
    if (word == "nonpreemptive") return QueueDiscipline::nonpreemptive;
    bad_word(word, key, queue_discipline_words());
}
Policy parse_policy(std::string_view word, std::string_view key) {
    for (const auto p : {Policy::report, Policy::hover, Policy::random_waypoint, Policy::greedy, Policy::file})
        if (word == to_string(p)) return p;
    bad_word(word, key, policy_words());
}
ServiceModel parse_service_model(std::string_view word, std::string_view key) {
    if (word == "soc") return ServiceModel::soc;
    if (word == "rate") return ServiceModel::rate;
    bad_word(word, key, service_model_words());
}

} // namespace davn::models
