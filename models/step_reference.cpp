// SPDX-License-Identifier: MIT
// The reference passes of the step kernel: blocks of fixed-size Eigen
// arrays with Eigen's SSE2 exp and log. This is the kernel every dataset
// was made with before the lanes (models/step_lanes.cpp); the lanes must
// give its bits, and the tests compare them with it.

#include "models/delay.hpp"
#include "models/energy.hpp"
#include "models/step_kernel.hpp"

#include <Eigen/Core>

// The reference's bits are Eigen's SSE2 packet functions without FMA: a build
// with FMA or AVX enabled for this file would fuse or widen them.
#if defined(EIGEN_VECTORIZE_FMA) || defined(__FMA__) || defined(__AVX__)
#error "models/step_reference.cpp must be built for SSE2 without FMA (the x86-64 baseline)"
#endif

#include <limits>
#include <numbers>

namespace davn::models {
namespace {

constexpr Eigen::Index block = detail::kernel_block;
using Blk = Eigen::Array<double, block, 1>;
using BlkMap = Eigen::Map<Blk>;
using CBlkMap = Eigen::Map<const Blk>;

constexpr double inf = std::numeric_limits<double>::infinity();

// What detail::atan2_deg needs of the blocks.
struct BlkOps {
    static Blk min(const Blk& a, double b) { return a.min(b); }
    static Blk max(const Blk& a, double b) { return a.max(b); }
    template <class Mask, class A, class B> static Blk select(const Mask& m, const A& a, const B& b) { return m.select(a, b); }
    static Blk constant(double x) { return Blk::Constant(x); }
};

} // namespace

template <> struct Ops<Blk> {
    static Blk exp(const Blk& x) { return x.exp(); }
    static Blk log2(const Blk& x) { return x.log() * (1.0 / std::numbers::ln2); }
    static Blk atan2_deg(double y, const Blk& x) { return detail::atan2_deg<BlkOps>(y, x); }
    static Blk above(const Blk& x, double limit) { return (x > limit).cast<double>(); }
};

namespace {

void links(const detail::KernelConstants& k, const detail::LinksArrays& a) {
    const std::size_t n = a.n, np = detail::padded(n), U = k.uavs;
    Blk vx, vy;
    for (std::size_t b = 0; b < np; b += block) {
        const std::size_t m = std::min<std::size_t>(block, n - b);
        // Padding rows (beyond n) sit at the origin.
        vx.setZero();
        vy.setZero();
        for (std::size_t j = 0; j < m; ++j) {
            vx[j] = a.vehicle_x_m[b + j];
            vy[j] = a.vehicle_y_m[b + j];
        }
        for (std::size_t i = 0; i < U; ++i) {
            const double z = a.uav_z_m[i];
            BlkMap dh(a.d_hor + i * np + b), d2(a.d2 + i * np + b), rx(a.rx + i * np + b);
            const Blk dh2 = (vx - a.uav_x_m[i]).square() + (vy - a.uav_y_m[i]).square();
            dh = dh2.sqrt();
            d2 = dh2 + z * z;
            const Blk theta = elevation_deg<Blk>(dh, z);
            const Blk plos = los_probability(theta, k.ch);
            rx = d2v_received_power_w<Blk>(d2, plos, k.ch);
        }
        Blk best = Blk::Constant(-inf), best_index = Blk::Constant(-1.0);
        for (std::size_t i = 0; i < U; ++i) {
            Blk interference = Blk::Zero();
            if (k.ch.interference)
                for (std::size_t o = 0; o < U; ++o)
                    if (o != i) interference += CBlkMap(a.rx + o * np + b);
            BlkMap sinr(a.sinr + i * np + b);
            sinr = models::sinr<Blk>(CBlkMap(a.rx + i * np + b), interference, k.ch.noise_w);
            // Evaluated once: a lazy expression would see `best` after its update.
            const Eigen::Array<bool, block, 1> take = (CBlkMap(a.d_hor + i * np + b) <= k.range_m) && (sinr > best);
            best = take.select(sinr, best);
            best_index = take.select(Blk::Constant(static_cast<double>(i)), best_index);
        }
        BlkMap(a.best + b) = (best_index < 0.0).select(Blk::Ones(), best);
        BlkMap(a.best_index + b) = best_index;
    }
    for (std::size_t i = 0; i < U; ++i) a.vehicles[i] = a.in_range[i] = 0;
    for (std::size_t j = 0; j < n; ++j) {
        a.serving[j] = static_cast<std::int32_t>(a.best_index[j]);
        if (a.serving[j] >= 0) ++a.vehicles[a.serving[j]];
        for (std::size_t i = 0; i < U; ++i) a.in_range[i] += a.d_hor[i * np + j] <= k.range_m;
    }
}

// D13, D14, D22 over one block of links.
struct LinkBlock {
    Blk rate, energy, w1, w2;
};
void link_block(const detail::KernelConstants& k, const Blk& sinr, const Blk& d2, const Blk& s1, const Blk& s2,
                LinkBlock& o) {
    o.rate = shannon_rate_bps(sinr, k.ch.bandwidth_hz);
    // transmission_s of the link's four messages, with one division.
    const Blk per_bit = 1.0 / o.rate;
    const Blk message = k.message_bits * per_bit;
    o.energy = message_energy_j(message, k.ch.tx_power_w);
    const Blk prop = propagation_s<Blk>(d2.sqrt(), k.ch);
    o.w1 = request_delay_s<Blk>(prop, k.req1_bits * per_bit, s1, message);
    o.w2 = request_delay_s<Blk>(prop, k.req2_bits * per_bit, s2, message);
}

void served(const detail::KernelConstants& k, const detail::ServedArrays& a) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    const std::size_t n = a.n, np = detail::padded(n);
    LinkBlock o;
    Blk d2, s1, s2;
    for (std::size_t b = 0; b < np; b += block) {
        const std::size_t m = std::min<std::size_t>(block, n - b);
        // An uncovered vehicle's lane (length 1, no sojourn) is computed and dropped.
        d2.setOnes();
        s1.setZero();
        s2.setZero();
        for (std::size_t j = 0; j < m; ++j) {
            const auto i = static_cast<std::int64_t>(a.best_index[b + j]);
            if (i < 0) continue;
            d2[j] = a.d2[i * np + b + j];
            s1[j] = a.s1[i];
            s2[j] = a.s2[i];
        }
        const CBlkMap sinr(a.best + b);
        link_block(k, sinr, d2, s1, s2, o);
        const Blk mean = arrival_weighted_mean(o.w1, o.w2, k.l1, k.l2);
        const Blk miss = deadline_miss_share(o.w1, o.w2, k.l1, k.l2, k.deadline_s);
        for (std::size_t j = 0; j < m; ++j) {
            const bool on = a.best_index[b + j] >= 0.0;
            a.sinr[b + j] = on ? sinr[j] : nan;
            a.rate_bps[b + j] = on ? o.rate[j] : nan;
            a.energy_j[b + j] = on ? o.energy[j] : nan;
            a.delay1_s[b + j] = on ? o.w1[j] : nan;
            a.delay2_s[b + j] = on ? o.w2[j] : nan;
            a.delay_s[b + j] = on ? mean[j] : nan;
            a.miss[b + j] = on ? miss[j] : nan;
        }
    }
}

void link_row(const detail::KernelConstants& k, const detail::LinkRowArrays& a) {
    const Blk s1 = Blk::Constant(a.s1), s2 = Blk::Constant(a.s2);
    LinkBlock o;
    for (std::size_t b = 0; b < a.np; b += block) {
        link_block(k, CBlkMap(a.sinr + b), CBlkMap(a.d2 + b), s1, s2, o);
        BlkMap(a.rate_bps + b) = o.rate;
        BlkMap(a.energy_j + b) = o.energy;
        BlkMap(a.delay1_s + b) = o.w1;
        BlkMap(a.delay2_s + b) = o.w2;
    }
}

} // namespace

void detail::scalar_sums(const KernelConstants&, const SumArrays& a) {
    for (std::size_t j = 0; j < a.n; ++j) {
        const std::int32_t i = a.serving[j];
        if (i < 0) continue;
        for (std::size_t f = 0; f < 7; ++f)
            if (a.rows[f] != nullptr) a.sums[f][i] += a.rows[f][j];
    }
}

const detail::Kernel detail::reference_kernel{"reference", links, served, link_row, detail::scalar_sums};

} // namespace davn::models
