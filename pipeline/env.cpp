// SPDX-License-Identifier: MIT
#include "pipeline/env.hpp"

#include "common/error.hpp"
#include "formats/dataset.hpp"
#include "formats/trace.hpp"
#include "models/energy.hpp"
#include "models/rng.hpp"
#include "pipeline/replay.hpp"
#include "pipeline/scenario.hpp"
#include "pipeline/steps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace davn::pipeline {

Environment::Environment(const std::filesystem::path& trace_path, Config config, EnvOptions options)
    : m_config(std::move(config)), m_options(options) {
    if (m_config.params.trajectory.policy == models::Policy::file) {
        config_error(m_config, "trajectory.policy", "cannot start the environment with trajectory.policy \"file\"",
                     "its UAVs start where a seeded policy puts them, or at reset()'s positions");
    }
    validate_for_trace(m_config, [&] {
        return trace_scenario(formats::TraceReader(trace_path), trace_path.filename().string());
    });
    if (m_options.episode_steps == 0) {
        throw UsageError("an episode needs at least one step (episode_steps >= 1)");
    }
    if (const auto& a = m_options.density_area) {
        if (!std::isfinite(a->x_min_m) || !std::isfinite(a->y_min_m) || !std::isfinite(a->x_max_m) ||
            !std::isfinite(a->y_max_m) || !(a->x_min_m < a->x_max_m) || !(a->y_min_m < a->y_max_m)) {
            throw UsageError(fmt::format("the density grid's box (x_min {}, y_min {}, x_max {}, y_max {}) m must be "
                                         "finite, with x_min < x_max and y_min < y_max",
                                         a->x_min_m, a->y_min_m, a->x_max_m, a->y_max_m));
        }
    }

    const formats::TraceReader trace(trace_path);
    const auto name = trace_path.filename().string();
    // The effective config over the trace's scenario, as the replay's (D31).
    const auto scenario = trace_scenario(trace, name);
    if (scenario.changes_config()) {
        m_config = scenario_config(m_config, scenario);
        validate(m_config);
        settle_road_hover_points(m_config, scenario, trace);
    }
    if (m_options.density_area) {
        m_density_area = *m_options.density_area;
    } else if (scenario.area) {
        // D31: the map spans the road's area.
        m_density_area = *scenario.area;
        m_density_counts_outside = true;
        const auto& a = m_density_area;
        if (m_options.density_grid > 0 && !(a.x_min_m < a.x_max_m && a.y_min_m < a.y_max_m)) {
            throw UsageError(fmt::format("cannot span the density grid over the road's area of '{}' (x_min {}, y_min "
                                         "{}, x_max {}, y_max {}) m: it has no extent along {}; give the grid's box "
                                         "(density_area)",
                                         name, a.x_min_m, a.y_min_m, a.x_max_m, a.y_max_m,
                                         a.x_min_m < a.x_max_m ? "y" : "x"));
        }
    }
    const auto& p = m_config.params;
    check_step_length(trace, name, p.scenario.step_s);
    m_steps = trace.step_count();
    auto traffic_side = std::make_shared<Traffic>();
    auto& side = *traffic_side;
    if (m_steps < 2) {
        throw Error(fmt::format("trace '{}' has {} step(s): an episode needs two at least", name, m_steps));
    }
    side.time = trace.tables().time;
    side.collisions = trace_collision_events(trace, p.scenario.step_s);

    // The traffic side of every step, as the replay computes it.
    StepTraffic traffic(trace, p.safety, p.scenario.step_s);
    const bool leader = side.has_leader = traffic.has_leader();
    const auto records = trace.record_count();
    side.offset.reserve(m_steps + 1);
    side.offset.push_back(0);
    side.x.reserve(records);
    side.y.reserve(records);
    if (leader) {
        side.risky.reserve(records);
        side.blocking.reserve(records);
    }
    for_each_step(trace, replay_columns(leader),
                  [&](std::uint64_t t, const formats::TraceRecords& rec, std::size_t first, std::size_t n) {
                      traffic.step(t, rec, first, n);
                      side.x.insert(side.x.end(), rec.x.begin() + first, rec.x.begin() + first + n);
                      side.y.insert(side.y.end(), rec.y.begin() + first, rec.y.begin() + first + n);
                      const auto r = traffic.risky_time_s();
                      const auto b = traffic.blocking_time_s();
                      side.risky.insert(side.risky.end(), r.begin(), r.end());
                      side.blocking.insert(side.blocking.end(), b.begin(), b.end());
                      side.offset.push_back(side.x.size());
                  });

    // The UAVs are those of the config's policy (D29), whose states at every
    // step are the episodes' starts (advanced from step 0, as the replay does).
    const auto placement = models::make_placement(p, m_config.seed, m_steps);
    m_uavs = placement->uavs();
    side.policy.resize(m_steps * m_uavs);
    models::UavStates at;
    for (std::uint64_t t = 0; t < m_steps; ++t) {
        const auto a = side.offset[t], n = side.offset[t + 1] - a;
        placement->next(t, std::span<const double>(side.x).subspan(a, n), std::span<const double>(side.y).subspan(a, n), at);
        for (std::size_t i = 0; i < m_uavs; ++i) {
            side.policy[t * m_uavs + i] = {at.x_m[i], at.y_m[i], at.z_m[i], at.move_energy_j[i], at.heading[i]};
        }
    }
    if (p.uav.speeds_kmh.size() != m_uavs) {
        config_error(m_config, "uav.speeds_kmh", fmt::format("invalid length {} of 'uav.speeds_kmh'", p.uav.speeds_kmh.size()),
                     fmt::format("the environment's {} UAVs need one speed each (or one value for all)", m_uavs));
    }
    for (const double v : p.uav.speeds_kmh) {
        m_max_horizontal_mps.push_back(v / 3.6);
    }
    m_traffic = std::move(traffic_side);
    m_reference_energy_j = models::propulsion_power_w(0.0, p.energy) * p.scenario.step_s;
    m_observation.resize(m_uavs * formats::feature_count);
    m_density.resize(m_options.density_grid * m_options.density_grid);
    m_clipped.resize(m_uavs);
}

double Environment::max_vertical_mps() const noexcept {
    return m_config.params.trajectory.vertical_speed_kmh / 3.6;
}

std::uint64_t Environment::start_for_seed(std::uint64_t seed) const {
    // Starts 0 .. T-1-L leave L steps after the start; a shorter trace has one episode, from 0.
    const auto L = m_options.episode_steps;
    if (m_steps - 1 <= L) {
        return 0;
    }
    const auto starts = m_steps - L;
    models::Xoshiro256ss rng(splitmix64_mix(seed));
    return std::min(starts - 1, static_cast<std::uint64_t>(rng.next_double() * static_cast<double>(starts)));
}

std::uint64_t Environment::next_episode_seed(std::uint64_t seed) noexcept {
    return splitmix64_mix(seed + 0x9e3779b97f4a7c15ULL);
}

double Environment::time_s() const { return m_traffic->time.at(m_t); }

std::int32_t Environment::collisions() const { return m_traffic->collisions.at(m_t); }

void Environment::reset(std::uint64_t start, std::span<const double> positions) {
    if (start >= m_steps - 1) {
        throw UsageError(fmt::format("an episode cannot start at step {}: the trace's last step is {}", start,
                                     m_steps - 1));
    }
    const auto& p = m_config.params;
    if (!positions.empty()) {
        if (positions.size() != m_uavs * 3) {
            throw UsageError(fmt::format("start positions: {} values given, {} UAVs need {} (x, y, z each)",
                                         positions.size(), m_uavs, m_uavs * 3));
        }
        m_uav.resize(m_uavs);
        for (std::size_t i = 0; i < m_uavs; ++i) {
            m_uav.x_m[i] = positions[3 * i];
            m_uav.y_m[i] = positions[3 * i + 1];
            m_uav.z_m[i] = positions[3 * i + 2];
            if (!std::isfinite(m_uav.x_m[i]) || !std::isfinite(m_uav.y_m[i]) || !(m_uav.z_m[i] >= p.trajectory.z_min_m) ||
                !(m_uav.z_m[i] <= p.trajectory.z_max_m)) {
                throw UsageError(fmt::format("start position of UAV {} ({}, {}, {}) must be finite with z in [{}, {}] m",
                                             i + 1, m_uav.x_m[i], m_uav.y_m[i], m_uav.z_m[i], p.trajectory.z_min_m,
                                             p.trajectory.z_max_m));
            }
        }
        models::account_motion(nullptr, m_uav, p.scenario.step_s, p);
    } else {
        m_uav.resize(m_uavs);
        for (std::size_t i = 0; i < m_uavs; ++i) {
            const auto& at = m_traffic->policy[start * m_uavs + i];
            m_uav.x_m[i] = at.x_m;
            m_uav.y_m[i] = at.y_m;
            m_uav.z_m[i] = at.z_m;
            m_uav.heading[i] = at.heading;
            m_uav.move_energy_j[i] = at.move_energy_j;
        }
    }
    m_t = start;
    m_k = 0;
    m_started = true;
    m_score.emplace(m_uavs, m_options.reward, m_reference_energy_j);
    m_truncated = false;
    std::fill(m_clipped.begin(), m_clipped.end(), std::uint8_t{0});
    evaluate();
}

void Environment::step(std::span<const double> action) {
    if (!m_started || m_truncated) {
        throw UsageError(m_started ? "the episode has ended: call reset() to start another"
                                   : "call reset() before step()");
    }
    if (action.size() != m_uavs * 3) {
        throw UsageError(fmt::format("action: {} values given, {} UAVs need {} (vx, vy, vz each)", action.size(),
                                     m_uavs, m_uavs * 3));
    }
    const auto& p = m_config.params;
    const double dt = p.scenario.step_s;
    const double vz_max = max_vertical_mps();
    // The whole command is checked before any UAV moves: a refused step changes nothing.
    for (std::size_t i = 0; i < m_uavs; ++i) {
        const double vx = action[3 * i], vy = action[3 * i + 1], vz = action[3 * i + 2];
        if (!std::isfinite(vx) || !std::isfinite(vy) || !std::isfinite(vz)) {
            throw UsageError(fmt::format("action of UAV {} ({}, {}, {}) is not finite", i + 1, vx, vy, vz));
        }
    }
    m_before = m_uav;
    for (std::size_t i = 0; i < m_uavs; ++i) {
        double vx = action[3 * i], vy = action[3 * i + 1], vz = action[3 * i + 2];
        // A command at the limit computed from positions may exceed it by a
        // rounding error; only what exceeds it by more is clipped.
        constexpr double rounding = 1.0 + 1e-12;
        bool clipped = false;
        const double h = std::hypot(vx, vy);
        if (h > m_max_horizontal_mps[i] * rounding) {
            const double s = m_max_horizontal_mps[i] / h;
            vx *= s;
            vy *= s;
            clipped = true;
        }
        if (std::abs(vz) > vz_max * rounding) {
            vz = std::copysign(vz_max, vz);
            clipped = true;
        }
        m_clipped[i] = clipped ? 1 : 0;
        m_uav.x_m[i] = m_before.x_m[i] + vx * dt;
        m_uav.y_m[i] = m_before.y_m[i] + vy * dt;
        m_uav.z_m[i] = std::clamp(m_before.z_m[i] + vz * dt, p.trajectory.z_min_m, p.trajectory.z_max_m);
    }
    models::account_motion(&m_before, m_uav, dt, p);
    ++m_t;
    ++m_k;
    evaluate();
}

void Environment::evaluate() {
    const auto& p = m_config.params;
    models::StepInput in;
    in.vehicle_x_m = vehicle_x();
    in.vehicle_y_m = vehicle_y();
    in.uav_x_m = m_uav.x_m;
    in.uav_y_m = m_uav.y_m;
    in.uav_z_m = m_uav.z_m;
    in.move_energy_j = m_uav.move_energy_j;
    if (m_traffic->has_leader) {
        in.risky_time_s = step_rows(m_traffic->risky);
        in.blocking_time_s = step_rows(m_traffic->blocking);
    }
    models::evaluate_step(p, in, m_result);
    const auto n = in.vehicle_x_m.size();
    m_vehicles = static_cast<std::uint32_t>(n);

    const formats::UavStep uavs{m_uav.x_m, m_uav.y_m, m_uav.z_m, m_uav.heading};
    const auto F = formats::feature_count;
    m_reward = 0.0;
    for (std::size_t i = 0; i < m_uavs; ++i) {
        formats::observation_row(uavs, m_result, i, std::span<double>(m_observation).subspan(i * F, F));
        m_reward += reward_term(m_options.reward, m_result.vehicles[i], m_vehicles, m_result.mean_energy_j[i],
                                m_reference_energy_j);
    }
    // The score reads what a dataset of these steps would store.
    m_score->add_step(m_vehicles, collisions());
    const auto& r = m_result;
    for (std::size_t i = 0; i < m_uavs; ++i) {
        m_score->add_uav(i, r.vehicles[i], r.mean_delay_s[i], r.miss_share[i], r.mean_risky_time_s[i],
                         r.mean_blocking_time_s[i], r.mean_energy_j[i],
                         r.move_energy_j[i] + r.d2d_energy_sum_j[i] + r.d2v_energy_sum_j[i]);
    }

    if (const auto G = m_options.density_grid; G > 0) {
        std::fill(m_density.begin(), m_density.end(), 0.0);
        const auto& a = m_density_area;
        const double width = (a.x_max_m - a.x_min_m) / static_cast<double>(G);
        const double height = (a.y_max_m - a.y_min_m) / static_cast<double>(G);
        // The cell of a coordinate d metres past the box's low side; before
        // it the first, from its high side on the last.
        const auto cell = [G](double d, double size) {
            return d > 0.0 ? static_cast<std::size_t>(std::min(static_cast<double>(G - 1), d / size)) : std::size_t{0};
        };
        for (std::size_t j = 0; j < n; ++j) {
            const double x = in.vehicle_x_m[j], y = in.vehicle_y_m[j];
            if (!m_density_counts_outside && (x < a.x_min_m || x > a.x_max_m || y < a.y_min_m || y > a.y_max_m)) {
                continue;
            }
            m_density[cell(y - a.y_min_m, height) * G + cell(x - a.x_min_m, width)] += 1.0;
        }
    }
    m_truncated = m_k >= m_options.episode_steps || m_t + 1 >= m_steps;
}

void uav_details(const Environment& env, std::span<UavDetail> out) {
    const auto& r = env.result();
    const auto clipped = env.clipped();
    for (std::size_t i = 0; i < env.uavs(); ++i) {
        out[i] = {clipped[i] != 0,        static_cast<std::int32_t>(r.in_range[i]),
                  r.d2v_energy_mean_j[i], r.d2v_energy_sum_j[i],
                  r.d2d_energy_sum_j[i],  r.move_energy_j[i],
                  r.mean_delay1_s[i],     r.mean_delay2_s[i],
                  r.miss_share[i],        r.sojourn1_s[i],
                  r.sojourn2_s[i],        r.load[i],
                  r.unstable[i] != 0};
    }
}

Score Environment::episode_score() const {
    if (!m_score) throw UsageError("call reset() before asking for the episode's score");
    Score s;
    s.trajectory_source = "environment";
    m_score->finish(s, step_s());
    return s;
}

} // namespace davn::pipeline
