// SPDX-License-Identifier: MIT
#include "models/safety.hpp"

#include "common/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace davn::models {
namespace {

// Never equal to a real step or to step - 1.
constexpr std::int64_t never = std::numeric_limits<std::int64_t>::min();

void grow(SafetyState& st, std::size_t id) {
    if (id < st.last_step.size()) return;
    const std::size_t n = std::max<std::size_t>(id + 1, st.last_step.size() * 2);
    st.last_step.resize(n, never);
    st.risky_steps.resize(n, 0);
    st.blocking_steps.resize(n, 0);
    st.blocking_mark.resize(n, never);
}

} // namespace

bool is_risky(double v, double gap, double v_leader, bool has_leader, const SafetyParams& s) noexcept {
    if (!has_leader || gap < 0.0 || gap > s.leader_distance_m) return false;
    const double closing = v - v_leader;
    return closing > 0.0 && gap < s.ttc_s * closing; // gap / closing < ttc without dividing
}

void safety_step(std::int64_t step, const SafetyInput& in, const SafetyParams& s, double step_s,
                 SafetyState& st, std::span<double> risky_time_s, std::span<double> blocking_time_s,
                 std::span<std::uint8_t> risky, std::span<std::uint8_t> blocking) {
    const std::size_t n = in.vehicle.size();
    const auto check = [n](std::string_view what, std::size_t got) {
        if (got != n)
            throw Error(fmt::format("cannot evaluate safety step: '{}' has {} entries, expected {}", what, got, n));
    };
    check("speed_mps", in.speed_mps.size());
    check("leader", in.leader.size());
    check("leader_gap_m", in.leader_gap_m.size());
    check("leader_speed_mps", in.leader_speed_mps.size());
    check("emergency", in.emergency.size());
    check("risky_time_s", risky_time_s.size());
    check("blocking_time_s", blocking_time_s.size());
    if (!risky.empty()) check("risky", risky.size());
    if (!blocking.empty()) check("blocking", blocking.size());
    for (std::size_t r = 0; r < n; ++r) grow(st, in.vehicle[r]);
    // Pass 1: mark the leaders of emergency vehicles close behind them.
    for (std::size_t r = 0; r < n; ++r) {
        if (!in.emergency[r] || in.leader[r] < 0) continue;
        const double gap = in.leader_gap_m[r];
        if (gap < 0.0 || gap > s.blocking_distance_m) continue;
        const auto leader = static_cast<std::size_t>(in.leader[r]);
        grow(st, leader);
        st.blocking_mark[leader] = step;
    }
    // Pass 2: episodes.
    for (std::size_t r = 0; r < n; ++r) {
        const std::size_t id = in.vehicle[r];
        const bool continued = st.last_step[id] == step - 1;
        st.last_step[id] = step;
        const bool is_r = is_risky(in.speed_mps[r], in.leader_gap_m[r], in.leader_speed_mps[r],
                                   in.leader[r] >= 0, s);
        const bool is_b = st.blocking_mark[id] == step;
        st.risky_steps[id] = is_r ? (continued ? st.risky_steps[id] : 0) + 1 : 0;
        st.blocking_steps[id] = is_b ? (continued ? st.blocking_steps[id] : 0) + 1 : 0;
        risky_time_s[r] = static_cast<double>(st.risky_steps[id]) * step_s;
        blocking_time_s[r] = static_cast<double>(st.blocking_steps[id]) * step_s;
        if (!risky.empty()) risky[r] = is_r;
        if (!blocking.empty()) blocking[r] = is_b;
    }
}

} // namespace davn::models
