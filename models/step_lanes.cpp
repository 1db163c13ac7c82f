// SPDX-License-Identifier: MIT
// The step kernel's passes on lanes (models/lanes.hpp). Built once per
// instruction set with DAVN_LANES naming the variant (baseline, avx2,
// avx512) and that set's compiler flags; models/step.cpp dispatches.

#include "models/delay.hpp"
#include "models/energy.hpp"
#include "models/lanes.hpp"
#include "models/params.hpp"
#include "models/step_kernel.hpp"

#include <cstdint>

#ifndef DAVN_LANES
#error "DAVN_LANES must name the variant"
#endif

namespace davn::models {
namespace {

// What detail::atan2_deg needs of the lanes.
struct LaneOps {
    static V min(V a, double b) { return models::min(a, V::all(b)); }
    static V max(V a, double b) { return models::max(a, V::all(b)); }
    static V select(M m, V a, V b) { return models::select(m, a, b); }
    static V constant(double x) { return V::all(x); }
};

} // namespace

V Ops<V>::atan2_deg(double y, const V& x) { return detail::atan2_deg<LaneOps>(y, x); }

namespace {

static_assert(detail::kernel_block % lanes == 0);

using RawI32 = std::int32_t __attribute__((vector_size(lanes * sizeof(std::int32_t))));

// The first m of a lane's values (m <= lanes) into p.
void store_first(V x, double* p, std::size_t m) {
    if (m == lanes) {
        x.store(p);
        return;
    }
    double t[lanes];
    x.store(t);
    __builtin_memcpy(p, t, m * sizeof(double));
}

V iota() {
    double t[lanes];
    for (int j = 0; j < lanes; ++j) t[j] = j;
    return V::load(t);
}

// The sum of a lane's values, in lane order (exact: they are counts).
double lane_sum(V x) {
    double s = 0.0;
    for (int j = 0; j < lanes; ++j) s += x.v[j];
    return s;
}

// The first m of a lane at p (m <= lanes), zeros after them.
V load_first(const double* p, std::size_t m) {
    if (m == lanes) return V::load(p);
    double t[lanes];
    for (std::size_t j = 0; j < lanes; ++j) t[j] = j < m ? p[j] : 0.0;
    return V::load(t);
}

void links(const detail::KernelConstants& k, const detail::LinksArrays& a) {
    const std::size_t n = a.n, np = detail::padded(n), U = k.uavs;
    const V lane = iota();
    auto first = [n](std::size_t b) { return b >= n ? 0 : n - b < lanes ? n - b : lanes; };
    // UAV by UAV over all vehicles: a long stream of independent lanes.
    // Padding rows (beyond n) sit at the origin, as in the reference.
    for (std::size_t i = 0; i < U; ++i) {
        const double z = a.uav_z_m[i], ux = a.uav_x_m[i], uy = a.uav_y_m[i];
        V in_range = V::all(0.0);
        for (std::size_t b = 0; b < np; b += lanes) {
            const std::size_t m = first(b);
            const V ex = load_first(a.vehicle_x_m + b, m) - ux, ey = load_first(a.vehicle_y_m + b, m) - uy;
            const V dh2 = ex * ex + ey * ey;
            const V dh = sqrt(dh2), d2 = dh2 + z * z;
            dh.store(a.d_hor + i * np + b);
            d2.store(a.d2 + i * np + b);
            in_range = in_range + select((lane < static_cast<double>(m)) && (dh <= k.range_m), V::all(1.0), V::all(0.0));
            const V plos = los_probability(elevation_deg<V>(dh, z), k.ch);
            d2v_received_power_w<V>(d2, plos, k.ch).store(a.rx + i * np + b);
        }
        a.in_range[i] = static_cast<std::uint32_t>(lane_sum(in_range));
    }
    V vehicles[max_uavs];
    for (std::size_t i = 0; i < U; ++i) vehicles[i] = V::all(0.0);
    for (std::size_t b = 0; b < np; b += lanes) {
        const std::size_t m = first(b);
        V best = V::all(-__builtin_inf()), best_index = V::all(-1.0);
        for (std::size_t i = 0; i < U; ++i) {
            V interference = V::all(0.0);
            if (k.ch.interference)
                for (std::size_t o = 0; o < U; ++o)
                    if (o != i) interference = interference + V::load(a.rx + o * np + b);
            const V s = models::sinr<V>(V::load(a.rx + i * np + b), interference, k.ch.noise_w);
            s.store(a.sinr + i * np + b);
            const M take = (V::load(a.d_hor + i * np + b) <= k.range_m) && (s > best);
            best = select(take, s, best);
            best_index = select(take, V::all(static_cast<double>(i)), best_index);
        }
        select(best_index < 0.0, V::all(1.0), best).store(a.best + b);
        best_index.store(a.best_index + b);
        const M valid = lane < static_cast<double>(m);
        for (std::size_t i = 0; i < U; ++i)
            vehicles[i] = vehicles[i] + select(valid && (best_index == static_cast<double>(i)), V::all(1.0), V::all(0.0));
        const RawI32 serving = __builtin_convertvector(best_index.v, RawI32);
        __builtin_memcpy(a.serving + b, &serving, m * sizeof(std::int32_t));
    }
    for (std::size_t i = 0; i < U; ++i) a.vehicles[i] = static_cast<std::uint32_t>(lane_sum(vehicles[i]));
}

// D13, D14, D22 of a lane of links.
struct LinkLane {
    V rate, energy, w1, w2;
};
LinkLane link_lane(const detail::KernelConstants& k, V sinr, V d2, V s1, V s2) {
    LinkLane o;
    o.rate = shannon_rate_bps<V>(sinr, k.ch.bandwidth_hz);
    // transmission_s of the link's four messages, with one division.
    const V per_bit = 1.0 / o.rate;
    const V message = k.message_bits * per_bit;
    o.energy = message_energy_j<V>(message, k.ch.tx_power_w);
    const V prop = propagation_s<V>(sqrt(d2), k.ch);
    o.w1 = request_delay_s<V>(prop, k.req1_bits * per_bit, s1, message);
    o.w2 = request_delay_s<V>(prop, k.req2_bits * per_bit, s2, message);
    return o;
}

void served(const detail::KernelConstants& k, const detail::ServedArrays& a) {
    const std::size_t n = a.n, np = detail::padded(n), U = k.uavs;
    const V nan = V::all(__builtin_nan(""));
    for (std::size_t b = 0; b < n; b += lanes) {
        const std::size_t m = n - b < lanes ? n - b : lanes;
        const V best_index = V::load(a.best_index + b);
        // The serving link's length and sojourns, picked lane by lane; an
        // uncovered vehicle's lane (length 1, no sojourn) is computed and dropped.
        V d2 = V::all(1.0), s1 = V::all(0.0), s2 = V::all(0.0);
        for (std::size_t i = 0; i < U; ++i) {
            const M is = best_index == static_cast<double>(i);
            d2 = select(is, V::load(a.d2 + i * np + b), d2);
            s1 = select(is, V::all(a.s1[i]), s1);
            s2 = select(is, V::all(a.s2[i]), s2);
        }
        const V sinr = V::load(a.best + b);
        const LinkLane o = link_lane(k, sinr, d2, s1, s2);
        const M off = best_index < 0.0;
        store_first(select(off, nan, sinr), a.sinr + b, m);
        store_first(select(off, nan, o.rate), a.rate_bps + b, m);
        store_first(select(off, nan, o.energy), a.energy_j + b, m);
        store_first(select(off, nan, o.w1), a.delay1_s + b, m);
        store_first(select(off, nan, o.w2), a.delay2_s + b, m);
        store_first(select(off, nan, arrival_weighted_mean(o.w1, o.w2, k.l1, k.l2)), a.delay_s + b, m);
        store_first(select(off, nan, deadline_miss_share(o.w1, o.w2, k.l1, k.l2, k.deadline_s)), a.miss + b, m);
    }
}

void link_row(const detail::KernelConstants& k, const detail::LinkRowArrays& a) {
    const V s1 = V::all(a.s1), s2 = V::all(a.s2);
    for (std::size_t b = 0; b < a.np; b += lanes) {
        const LinkLane o = link_lane(k, V::load(a.sinr + b), V::load(a.d2 + b), s1, s2);
        o.rate.store(a.rate_bps + b);
        o.energy.store(a.energy_j + b);
        o.w1.store(a.delay1_s + b);
        o.w2.store(a.delay2_s + b);
    }
}

// The sums with UAV i in lane i, in registers: each row adds its value to
// its UAV's lane and +0 to the others, which leaves them as they are, so
// each UAV's sum takes the reference's additions in the reference's order.
void sums(const detail::KernelConstants& k, const detail::SumArrays& a) {
    const std::size_t U = k.uavs;
    if (U > static_cast<std::size_t>(lanes)) {
        detail::scalar_sums(k, a);
        return;
    }
    const V lane = iota(), zero = V::all(0.0);
    V acc[7];
    for (auto& x : acc) x = zero;
    const bool risky = a.rows[5] != nullptr, blocking = a.rows[6] != nullptr;
    for (std::size_t j = 0; j < a.n; ++j) {
        const std::int32_t i = a.serving[j];
        if (i < 0) continue;
        const M mine = lane == static_cast<double>(i);
        for (std::size_t f = 0; f < 5; ++f) acc[f] = acc[f] + select(mine, V::all(a.rows[f][j]), zero);
        if (risky) acc[5] = acc[5] + select(mine, V::all(a.rows[5][j]), zero);
        if (blocking) acc[6] = acc[6] + select(mine, V::all(a.rows[6][j]), zero);
    }
    for (std::size_t f = 0; f < 7; ++f)
        if (a.rows[f] != nullptr)
            for (std::size_t i = 0; i < U; ++i) a.sums[f][i] = acc[f].v[i];
}

} // namespace

#define DAVN_KERNEL_NAME_(v) lanes_##v
#define DAVN_KERNEL_NAME(v) DAVN_KERNEL_NAME_(v)
#define DAVN_STR_(v) #v
#define DAVN_STR(v) DAVN_STR_(v)
const detail::Kernel detail::DAVN_KERNEL_NAME(DAVN_LANES){DAVN_STR(DAVN_LANES), links, served, link_row, sums};

} // namespace davn::models
