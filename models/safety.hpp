// SPDX-License-Identifier: MIT
#pragma once

// Risky and blocking time per vehicle, D24-D26 (the report's Algorithm 2
// takes them "from vehicle state information").
//
// The episode state lives in an explicit SafetyState that the caller passes
// to every step, in step order; nothing is kept anywhere else.

#include "models/params.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace davn::models {

// One step of the trace, one row per vehicle present (any order).
struct SafetyInput {
    std::span<const std::uint32_t> vehicle;   // trace-wide vehicle index (key of the state)
    std::span<const double> speed_mps;
    std::span<const std::int64_t> leader;     // trace-wide index of the FCD leader, -1 for none
    std::span<const double> leader_gap_m;     // FCD leaderGap (negative = no leader)
    std::span<const double> leader_speed_mps; // FCD leaderSpeed
    std::span<const std::uint8_t> emergency;  // 1 for an emergency vehicle (base type, vClass emergency)
};

// Per trace-wide vehicle index; grows on demand. Start a trace with a fresh
// (default) state.
struct SafetyState {
    std::vector<std::int64_t> last_step;       // last step the vehicle was seen
    std::vector<std::uint32_t> risky_steps;    // length of the current risky episode, in steps
    std::vector<std::uint32_t> blocking_steps; // of the current blocking episode
    std::vector<std::int64_t> blocking_mark;   // step at which the vehicle was last found blocking
};

// D24: leader within leader_distance, faster than it, gap / (v - v_leader) < ttc.
bool is_risky(double speed_mps, double leader_gap_m, double leader_speed_mps, bool has_leader,
              const SafetyParams& s) noexcept;

// D24-D26 for step `step` (steps must be passed in increasing order; a
// vehicle absent from step - 1 starts a new episode). Writes, per input row,
// the durations risky_time_s and blocking_time_s (= consecutive steps ending
// now in that state * step_s, 0 when not in it) and, if not empty, the
// 0/1 states risky and blocking. Throws davn::Error when lengths disagree.
// D25: a vehicle is blocking when it is the FCD leader of an emergency
// vehicle whose leaderGap is in [0, blocking_distance] (SUMO's leader is the
// vehicle ahead on the same lane, so "on its lane" holds by construction).
void safety_step(std::int64_t step, const SafetyInput& in, const SafetyParams& s, double step_s,
                 SafetyState& state, std::span<double> risky_time_s, std::span<double> blocking_time_s,
                 std::span<std::uint8_t> risky = {}, std::span<std::uint8_t> blocking = {});

} // namespace davn::models
