// SPDX-License-Identifier: MIT
#pragma once

// The whole-step kernel: every vehicle against every UAV for one 0.4 s step
// (D8-D23, D18, D27 aggregates). This is the replay's hot path.
//
// What the pipeline passes, per step t:
//   - the vehicle columns of the step (x, y in m, the ring frame; n >= 0),
//   - each UAV's position at t (Trajectory::x_m/y_m/z_m[t]) and its move
//     energy into t (Trajectory::move_energy_j[t]),
//   - optionally the risky and blocking durations of the same rows
//     (models/safety.hpp, computed first), for the per-UAV means,
//   - the validated Params (validate() once per run, not per step).
// Outputs go into a caller-owned StepResult, reused across steps: its
// buffers grow when n does and are never shrunk, so a replay allocates only
// while n reaches its maximum. Results depend on nothing but the inputs
// (no threads, no state, same operation order every call), and not on the
// instruction set: every path below gives the reference's bits.

#include "models/params.hpp"
#include "models/queue.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace davn::models {

struct StepInput {
    std::span<const double> vehicle_x_m;     // n
    std::span<const double> vehicle_y_m;     // n (vehicles stand at z = 0)
    std::span<const double> uav_x_m;         // U, 1 to max_uavs (D28)
    std::span<const double> uav_y_m;         // U
    std::span<const double> uav_z_m;         // U, > 0
    std::span<const double> move_energy_j;   // U, E_move of this step (D17)
    std::span<const double> risky_time_s;    // n, or empty (then the means are NaN)
    std::span<const double> blocking_time_s; // n, or empty
};

namespace detail {
// Working arrays of the kernel (U * n each); not part of the results.
struct StepScratch {
    std::vector<double> d_hor, d2, rx, sinr, best, best_index;  // pass 1
    std::vector<double> link_s1, link_s2;                        // per UAV, pass 2's inputs
    std::vector<double> rate, energy, w1, w2;                    // one UAV's links (evaluate_links)
    std::vector<std::uint32_t> in_range;                         // per UAV (evaluate_links)
    std::vector<Sojourn> queues;
};
} // namespace detail

// Quantities of an uncovered vehicle are NaN (serving = -1). Means over
// zero served vehicles are NaN, except d2v_energy_mean_j = 0 (D18, D27).
struct StepResult {
    // Per vehicle (n entries, rows of the input), for its serving link.
    std::vector<std::int32_t> serving; // D8: UAV index, -1 when in no UAV's range
    std::vector<double> sinr;          // D13, linear
    std::vector<double> rate_bps;      // D13
    std::vector<double> d2v_energy_j;  // D14
    std::vector<double> delay1_s;      // D22, safety request
    std::vector<double> delay2_s;      // D22, state request
    std::vector<double> delay_s;       // D23, arrival-weighted mean of the two
    std::vector<double> miss;          // D23, arrival-weighted share of the classes over the deadline

    // Per UAV (U entries).
    std::vector<std::uint32_t> vehicles;  // D8: served vehicles (the report's rho_i)
    std::vector<std::uint32_t> in_range;  // vehicles within range_m (served or not)
    std::vector<double> mean_delay_s;     // D23: mean of delay_s over served vehicles
    std::vector<double> mean_delay1_s;    // D23
    std::vector<double> mean_delay2_s;    // D23
    std::vector<double> miss_share;       // D23: mean of miss over served vehicles
    std::vector<double> d2v_energy_mean_j; // D18 (0 with no served vehicle)
    std::vector<double> d2v_energy_sum_j;  // D18
    std::vector<double> d2d_energy_sum_j;  // D15/D18: sum over the other UAVs
    std::vector<double> move_energy_j;     // D17/D18 (copied from the input)
    std::vector<double> mean_energy_j;     // D18: d2v mean + d2d sum + move
    std::vector<double> sojourn1_s;        // D21, class 1 (+inf when unstable)
    std::vector<double> sojourn2_s;        // D21, class 2
    std::vector<double> load;              // D21: rho1 + rho2
    std::vector<std::uint8_t> unstable;    // D21: load >= 1
    std::vector<double> mean_risky_time_s;    // D26: over served vehicles
    std::vector<double> mean_blocking_time_s; // D26

    std::uint32_t uncovered = 0; // D8: vehicles in no UAV's range

    detail::StepScratch scratch;
};

// The kernel's paths: the reference (Eigen's SSE2 blocks, the kernel every
// dataset of model version 2 was first made with) and the lanes on each
// instruction set (models/lanes.hpp). Each gives the same bits; they differ
// in speed.
enum class Isa { reference, baseline, avx2, avx512 };
std::string_view isa_name(Isa isa) noexcept;
// The paths this CPU and build can run, reference first.
std::vector<Isa> supported_isas();
std::vector<std::string_view> supported_isa_names();
// The path evaluate_step takes: DAVN_ISA (reference, baseline, avx2, avx512)
// when set, else the fastest the CPU has (AVX-512, AVX2, else the
// reference: SSE2's two lanes are slower than its blocks). davn::Error, on first use, for a
// DAVN_ISA that is unknown or that this CPU cannot run.
Isa active_isa();

// D8-D23 for one step. Throws davn::Error when the spans' lengths disagree.
void evaluate_step(const Params& p, const StepInput& in, StepResult& out);
// The same on a given path (davn::Error when this CPU or build has none).
void evaluate_step(const Params& p, const StepInput& in, StepResult& out, Isa isa);

// Every link evaluated in full (n * U links): SINR, rate, D2V energy and
// both delay classes (with the queue of that UAV as loaded by its served
// vehicles). Index [i * n + j] = UAV i, vehicle j. For analyses and the
// benchmark; the replay uses evaluate_step.
struct LinkResult {
    std::vector<std::int32_t> serving;  // n, as in StepResult
    std::vector<std::uint32_t> vehicles; // U
    std::vector<std::uint8_t> in_range; // U * n
    std::vector<double> sinr, rate_bps, d2v_energy_j, delay1_s, delay2_s; // U * n
    detail::StepScratch scratch;
};
void evaluate_links(const Params& p, const StepInput& in, LinkResult& out);
void evaluate_links(const Params& p, const StepInput& in, LinkResult& out, Isa isa);

} // namespace davn::models
