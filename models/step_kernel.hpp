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
#include <numbers>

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

// D9's elevation atan2(z, d_hor) in degrees for z > 0, d_hor >= 0, on a
// block type T of a kernel whose L gives min(T, double), max(T, double),
// select(mask, T, T) and constant(double): reduce to t = lo / hi in [0, 1];
// above 0.66 use atan(t) = pi/4 + atan((t - 1) / (t + 1)), written as
// (lo - hi) / (lo + hi) so that each lane divides once; then Cephes' atan
// (rational minimax on |x| <= 0.66, relative error ~1e-17).
template <class L, class T> T atan2_deg(double z, const T& dh) {
    constexpr double P0 = -8.750608600031904122785e-1, P1 = -1.615753718733365076637e1,
                     P2 = -7.500855792314704667340e1, P3 = -1.228866684490136173410e2,
                     P4 = -6.485021904942025371773e1;
    constexpr double Q0 = 2.485846490142306297962e1, Q1 = 1.650270098316988542046e2,
                     Q2 = 4.328810604912902668951e2, Q3 = 4.853903996359136964868e2,
                     Q4 = 1.945506571482613964425e2;
    constexpr double pi = std::numbers::pi;
    const T lo = L::min(dh, z), hi = L::max(dh, z);
    const auto reduce = lo > 0.66 * hi;
    const T x = L::select(reduce, lo - hi, lo) / L::select(reduce, lo + hi, hi);
    const T y0 = L::select(reduce, L::constant(pi / 4.0), L::constant(0.0));
    const T x2 = x * x;
    const T num = (((P0 * x2 + P1) * x2 + P2) * x2 + P3) * x2 + P4;
    const T den = ((((x2 + Q0) * x2 + Q1) * x2 + Q2) * x2 + Q3) * x2 + Q4;
    const T at = y0 + (x + x * x2 * num / den);
    return L::select(dh <= z, pi / 2.0 - at, at) * (180.0 / pi);
}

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
