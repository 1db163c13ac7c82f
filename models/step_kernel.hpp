// SPDX-License-Identifier: MIT
#pragma once

// Inside the step kernel (models/step.cpp): its two passes over links, which
// do the transcendental work, as one table per implementation. The
// reference (models/step_reference.cpp, Eigen's blocks) and the lanes
// (models/step_lanes.cpp, one build per instruction set) give the same bits;
// models/step.cpp picks one and does the rest in row order.

#include "models/channel.hpp"

#include <cstddef>
#include <cstdint>

namespace davn::models::detail {

// Vehicles are processed in blocks; every per-link array is padded to it.
// (Internal linkage: each instruction set's lanes keep their own copy.)
inline constexpr std::size_t kernel_block = 16;
namespace {
constexpr std::size_t padded(std::size_t n) { return (n + kernel_block - 1) / kernel_block * kernel_block; }
} // namespace

// Everything the passes need from Params, in SI and pre-multiplied.
struct KernelConstants {
    ChannelConstants ch;
    std::size_t uavs = 0;
    double range_m = 0;
    double message_bits = 0; // 8 S: D2V/D2D message and the response of D22
    double req1_bits = 0, req2_bits = 0;
    double l1 = 0, l2 = 0; // per-vehicle arrival rates (D19)
    double deadline_s = 0;
};

// Pass 1 (D8-D13): geometry, received power and SINR of every link, and the
// serving UAV (in range, highest SINR, ties to the lowest index). Arrays of
// U * np at [i * np + j] (np = padded(n)); best (the serving link's SINR, or
// 1 when uncovered) and best_index (-1 when uncovered) of np. Rows j >= n
// are padding: their results are never read. Then D8's counts.
struct LinksArrays {
    const double* vehicle_x_m;  // n
    const double* vehicle_y_m;  // n
    std::size_t n;
    const double *uav_x_m, *uav_y_m, *uav_z_m;  // U
    double *d_hor, *d2, *rx, *sinr;             // U * np
    double *best, *best_index;                  // np
    std::int32_t* serving;                      // n: best_index
    std::uint32_t *vehicles, *in_range;         // U: served, and within range_m
};

// Pass 2 over each vehicle's serving link (D13, D14, D22, D23), from pass 1's
// best, best_index and d2 and the serving UAV's sojourn times s1, s2 (U).
// Outputs of n; NaN for an uncovered vehicle.
struct ServedArrays {
    const double *best, *best_index, *d2;  // np, np, U * np
    const double *s1, *s2;                 // U
    std::size_t n;
    double *sinr, *rate_bps, *energy_j, *delay1_s, *delay2_s, *delay_s, *miss;
};

// The same equations over np links of SINR sinr, squared 3-D length d2 and
// one UAV's sojourn times (evaluate_links, every link of a UAV).
struct LinkRowArrays {
    const double *sinr, *d2;  // np
    double s1, s2;
    std::size_t np;
    double *rate_bps, *energy_j, *delay1_s, *delay2_s;  // np
};

// D23, D26: per UAV, the sums over its served vehicles in row order of
// sums_of (delay, delay1, delay2, miss, D2V energy, risky, blocking; the
// last two may be null) into sums[k][i], which start at 0.
struct SumArrays {
    const std::int32_t* serving;  // n
    std::size_t n;
    const double* rows[7];  // n each
    double* sums[7];        // U each
};

struct Kernel {
    const char* name;
    void (*links)(const KernelConstants&, const LinksArrays&);
    void (*served)(const KernelConstants&, const ServedArrays&);
    void (*link_row)(const KernelConstants&, const LinkRowArrays&);
    void (*sums)(const KernelConstants&, const SumArrays&);
};

// The sums in row order, one UAV's at a time through memory: the
// reference's, and the lanes' when the UAVs outnumber a lane.
void scalar_sums(const KernelConstants& k, const SumArrays& a);

extern const Kernel reference_kernel;
extern const Kernel lanes_baseline;
#if defined(DAVN_LANES_X86)
extern const Kernel lanes_avx2;
extern const Kernel lanes_avx512;
#endif

} // namespace davn::models::detail
