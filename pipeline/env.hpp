// SPDX-License-Identifier: MIT
#pragma once

// A control environment over a stored trace (D30): the UAVs are moved by
// velocity commands, one step at a time, and observe what the replay's
// dataset would hold for them (D27). The traffic is the trace's, so a step
// is the replay's kernel and nothing else: no SUMO runs.
//
// The traffic side (vehicle positions, D24-D26 safety durations, D3
// collision events) depends on the trace alone and is computed once, for
// every step, when the environment is made. An episode is a window of
// the trace starting at a seeded step (docs/ENV.md).

#include "common/road.hpp"
#include "models/placement.hpp"
#include "models/step.hpp"
#include "pipeline/config.hpp"
#include "pipeline/score.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace davn::pipeline {

struct EnvOptions {
    // step() calls per episode; an episode also ends at the trace's last step.
    std::uint64_t episode_steps = 750;  // 300 s of 0.4 s steps
    RewardWeights reward;
    // Cells per side of the optional vehicle-count grid (row-major, y rows,
    // x columns); 0 for none.
    std::size_t density_grid = 0;
    // The grid's box; none for the trace's (density_area() below).
    std::optional<Area> density_area;
};

// A trace without a road (trace-v1): the grid's box is the ring's square.
inline constexpr Area ring_density_area{-700.0, -700.0, 700.0, 700.0};

class Environment;

// info["uav"] of one UAV at one step: named as the dataset's /details.
struct UavDetail {
    bool clipped;  // the command was clipped to the UAV's speeds
    std::int32_t vehicles_in_range;
    double energy_d2v_mean, energy_d2v_sum, energy_d2d, energy_move;
    double delay_safety_mean, delay_state_mean, deadline_miss_share;
    double queue_sojourn_safety, queue_sojourn_state, queue_load;
    bool queue_unstable;
};
// The details of an environment's last reset or step, U records (info["uav"]).
void uav_details(const Environment& env, std::span<UavDetail> out);

class Environment {
public:
    // A copy shares the trace's side (read-only) and has its own episode.
    // Reads the trace and computes its traffic side. davn::Error for a trace
    // that cannot be replayed with `config` (the replay's checks).
    Environment(const std::filesystem::path& trace, Config config, EnvOptions options);

    std::size_t uavs() const noexcept { return m_uavs; }
    std::uint64_t trace_steps() const noexcept { return m_steps; }
    const Config& config() const noexcept { return m_config; }
    const EnvOptions& options() const noexcept { return m_options; }
    double step_s() const noexcept { return m_config.params.scenario.step_s; }
    double max_horizontal_mps(std::size_t uav) const { return m_max_horizontal_mps.at(uav); }
    double max_vertical_mps() const noexcept;
    // E_ref of the reward, J.
    double reference_energy_j() const noexcept { return m_reference_energy_j; }
    // The density grid's box (D31): EnvOptions::density_area when given,
    // else the road's area of a trace-v2, else ring_density_area. Over the
    // road's area a vehicle beyond it (on an outer lane of an edge at the
    // border: the network's boundary bounds the edges' centre lines) counts
    // in the nearest cell, so the grid holds every vehicle on the road; over
    // a given box or the ring's square a vehicle outside is not counted.
    const Area& density_area() const noexcept { return m_density_area; }
    bool density_counts_outside() const noexcept { return m_density_counts_outside; }

    // The episode's first step for a seed: uniform over the steps that
    // leave a whole episode, by xoshiro256** seeded with splitmix64_mix(seed).
    std::uint64_t start_for_seed(std::uint64_t seed) const;

    // The seed of the episode after one of `seed` (davn.Env's reset without
    // a seed, VectorEnv's autoreset): splitmix64's next output after state
    // `seed`, so that the sequences of seeds s and s + 1 share no seed
    // (s + 1 would give environment i's second episode environment i + 1's
    // first).
    static std::uint64_t next_episode_seed(std::uint64_t seed) noexcept;

    // Starts an episode at step `start`, with the UAVs where the config's
    // policy has them at that step (heading and move energy as the policy
    // gives them), or at `positions` (U * 3: x, y, z per UAV; heading and
    // move energy 0, as at a trajectory's first step). Evaluates that step.
    void reset(std::uint64_t start, std::span<const double> positions = {});

    // Moves each UAV by its velocity command (U * 3: vx, vy, vz in m/s),
    // clipped to |(vx, vy)| <= its horizontal speed and |vz| <= the vertical
    // speed (when over by more than 1e-12 relative), for one step; heights clamped to [z_min, z_max]. Then evaluates
    // the next step of the trace. davn::UsageError after the episode ended
    // or for a command of the wrong size or not finite.
    void step(std::span<const double> action);

    // What the last reset() or step() gave (nothing before the first reset()).
    bool started() const noexcept { return m_started; }
    std::uint64_t step_index() const noexcept { return m_t; }     // trace step
    std::uint64_t episode_step() const noexcept { return m_k; }   // step() calls since reset
    bool truncated() const noexcept { return m_truncated; }
    double time_s() const;
    double reward() const noexcept { return m_reward; }
    std::uint32_t vehicles() const noexcept { return m_vehicles; }  // on the road at this step
    std::int32_t collisions() const;                              // D3 events beginning at this step
    std::span<const double> observation() const noexcept { return m_observation; }  // U * F, D27
    std::span<const double> density() const noexcept { return m_density; }          // density_grid^2
    std::span<const std::uint8_t> clipped() const noexcept { return m_clipped; }     // per UAV, last command
    // The vehicles on the road at this step, as the step saw them (m).
    std::span<const double> vehicle_x() const { return step_rows(m_traffic->x); }
    std::span<const double> vehicle_y() const { return step_rows(m_traffic->y); }
    const models::UavStates& uav_states() const noexcept { return m_uav; }
    const models::StepResult& result() const noexcept { return m_result; }
    // The score of the steps since the last reset() (pipeline/score.hpp), as
    // davn score gives it for a replay of the same positions; nothing before it.
    Score episode_score() const;

private:
    void evaluate();
    std::span<const double> step_rows(const std::vector<double>& column) const {
        const auto& o = m_traffic->offset;
        return std::span<const double>(column).subspan(o[m_t], o[m_t + 1] - o[m_t]);
    }

    Config m_config;
    EnvOptions m_options;
    std::size_t m_uavs = 0;
    std::uint64_t m_steps = 0;
    std::vector<double> m_max_horizontal_mps;
    double m_reference_energy_j = 0.0;
    Area m_density_area = ring_density_area;
    bool m_density_counts_outside = false;

    // The traffic side, per step t: rows [offset[t], offset[t + 1]). Copies
    // of an environment share it (a VectorEnv's environments over one trace).
    struct PolicyState {
        double x_m, y_m, z_m, move_energy_j;
        std::int8_t heading;
    };
    struct Traffic {
        std::vector<double> time;
        std::vector<std::uint64_t> offset;
        bool has_leader = false;
        std::vector<double> x, y, risky, blocking;  // risky/blocking only with leader attributes
        std::vector<std::int32_t> collisions;
        std::vector<PolicyState> policy;  // the config's policy at every step, [t * U + i]
    };
    std::shared_ptr<const Traffic> m_traffic;

    std::uint64_t m_t = 0, m_k = 0;
    bool m_started = false, m_truncated = false;
    double m_reward = 0.0;
    std::uint32_t m_vehicles = 0;
    models::UavStates m_uav, m_before;
    models::StepResult m_result;
    std::optional<ScoreSum> m_score;
    std::vector<double> m_observation, m_density;
    std::vector<std::uint8_t> m_clipped;
};

} // namespace davn::pipeline
