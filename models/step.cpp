// SPDX-License-Identifier: MIT
#include "models/step.hpp"

#include "common/error.hpp"
#include "models/channel.hpp"
#include "models/delay.hpp"
#include "models/energy.hpp"
#include "models/queue.hpp"

#include <Eigen/Core>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace davn::models {
namespace {

// Vehicles are processed in blocks of fixed-size Eigen arrays: the compiler
// sees the trip count and unrolls, 8 independent packets per operation hide
// the latency of the divisions and exp/log, and Eigen's SSE2 exp/log
// (deterministic polynomial kernels, no fast-math) do the transcendental
// work. 16 measured fastest here (32: +8 %, 64: +15 %, 4: +70 % time).
constexpr Eigen::Index block = 16;
using Blk = Eigen::Array<double, block, 1>;
using BlkMap = Eigen::Map<Blk>;
using CBlkMap = Eigen::Map<const Blk>;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double pi = std::numbers::pi;

// atan2(z, d_hor) in degrees for z > 0, d_hor >= 0: reduce to t in [0, 1],
// then Cephes' atan (rational minimax on |x| <= 0.66, relative error ~1e-17).
Blk atan2_deg(double z, const Blk& dh) {
    constexpr double P0 = -8.750608600031904122785e-1, P1 = -1.615753718733365076637e1,
                     P2 = -7.500855792314704667340e1, P3 = -1.228866684490136173410e2,
                     P4 = -6.485021904942025371773e1;
    constexpr double Q0 = 2.485846490142306297962e1, Q1 = 1.650270098316988542046e2,
                     Q2 = 4.328810604912902668951e2, Q3 = 4.853903996359136964868e2,
                     Q4 = 1.945506571482613964425e2;
    // t = lo / hi; above 0.66 use atan(t) = pi/4 + atan((t - 1) / (t + 1)),
    // written as (lo - hi) / (lo + hi) so that each lane divides once.
    const Blk lo = dh.min(z), hi = dh.max(z);
    const auto reduce = lo > 0.66 * hi;
    const Blk x = reduce.select(lo - hi, lo) / reduce.select(lo + hi, hi);
    const Blk y0 = reduce.select(Blk::Constant(pi / 4.0), Blk::Zero());
    const Blk x2 = x * x;
    const Blk num = (((P0 * x2 + P1) * x2 + P2) * x2 + P3) * x2 + P4;
    const Blk den = ((((x2 + Q0) * x2 + Q1) * x2 + Q2) * x2 + Q3) * x2 + Q4;
    const Blk at = y0 + (x + x * x2 * num / den);
    return (dh <= z).select(pi / 2.0 - at, at) * (180.0 / pi);
}

} // namespace

// The equations' elementwise functions on whole blocks: Eigen's SSE2
// exp and log (deterministic polynomial kernels, no fast-math) and the
// atan above.
template <> struct Ops<Blk> {
    static Blk exp(const Blk& x) { return x.exp(); }
    static Blk log2(const Blk& x) { return x.log() * (1.0 / std::numbers::ln2); }
    static Blk atan2_deg(double y, const Blk& x) { return davn::models::atan2_deg(y, x); }
    static Blk above(const Blk& x, double limit) { return (x > limit).cast<double>(); }
};

namespace {

// Everything the kernel needs from Params, in SI and pre-multiplied.
struct Derived {
    ChannelConstants ch;
    std::size_t uavs = 0;
    double range_m = 0;
    double message_bits = 0; // 8 S: D2V/D2D message and the response of D22
    double req1_bits = 0, req2_bits = 0;
    double l1 = 0, l2 = 0; // per-vehicle arrival rates (D19)
    double deadline_s = 0;
};

Derived derive(const Params& p, std::size_t uavs) {
    Derived d;
    d.ch = channel_constants(p);
    d.uavs = uavs;
    d.range_m = p.uav.range_m;
    d.message_bits = 8.0 * p.channel.message_size_bytes;
    d.req1_bits = 8.0 * p.queue.safety_size_bytes;
    d.req2_bits = 8.0 * p.queue.state_size_bytes;
    d.l1 = p.queue.safety_rate_per_vehicle_hz;
    d.l2 = p.queue.state_rate_per_vehicle_hz;
    d.deadline_s = p.delay.deadline_s;
    return d;
}

void check_sizes(const StepInput& in) {
    const std::size_t n = in.vehicle_x_m.size(), u = in.uav_x_m.size();
    auto bad = [](std::string_view what, std::size_t got, std::size_t want) {
        throw Error(fmt::format("cannot evaluate step: '{}' has {} entries, expected {}", what, got, want));
    };
    if (in.vehicle_y_m.size() != n) bad("vehicle_y_m", in.vehicle_y_m.size(), n);
    if (!in.risky_time_s.empty() && in.risky_time_s.size() != n) bad("risky_time_s", in.risky_time_s.size(), n);
    if (!in.blocking_time_s.empty() && in.blocking_time_s.size() != n)
        bad("blocking_time_s", in.blocking_time_s.size(), n);
    if (u < 1 || u > max_uavs) {
        throw Error(fmt::format("cannot evaluate step: {} UAVs, expected 1 to {}", u, max_uavs));
    }
    if (in.uav_y_m.size() != u) bad("uav_y_m", in.uav_y_m.size(), u);
    if (in.uav_z_m.size() != u) bad("uav_z_m", in.uav_z_m.size(), u);
    if (in.move_energy_j.size() != u) bad("move_energy_j", in.move_energy_j.size(), u);
}

template <class T> void fit(std::vector<T>& v, std::size_t n) {
    if (v.size() != n) v.resize(n);
}

std::size_t padded(std::size_t n) { return (n + block - 1) / block * block; }

// Pass 1 (D8-D13): geometry, received power and SINR of every link, and the
// serving UAV (in range, highest SINR, ties to the lowest index). Fills
// scratch: d_hor, d2, rx, sinr at [i * np + j]; best (SINR, or 1 when
// uncovered) and best_index (-1 when uncovered) at [j].
void links_pass(const Derived& k, const StepInput& in, detail::StepScratch& s) {
    const std::size_t n = in.vehicle_x_m.size(), np = padded(n), U = k.uavs;
    fit(s.d_hor, U * np);
    fit(s.d2, U * np);
    fit(s.rx, U * np);
    fit(s.sinr, U * np);
    fit(s.best, np);
    fit(s.best_index, np);
    Blk vx, vy;
    for (std::size_t b = 0; b < np; b += block) {
        const std::size_t m = std::min<std::size_t>(block, n - b);
        // Padding rows (beyond n) sit at the origin; their results are never read.
        vx.setZero();
        vy.setZero();
        for (std::size_t j = 0; j < m; ++j) {
            vx[j] = in.vehicle_x_m[b + j];
            vy[j] = in.vehicle_y_m[b + j];
        }
        for (std::size_t i = 0; i < U; ++i) {
            const double z = in.uav_z_m[i];
            BlkMap dh(s.d_hor.data() + i * np + b), d2(s.d2.data() + i * np + b), rx(s.rx.data() + i * np + b);
            const Blk dh2 = (vx - in.uav_x_m[i]).square() + (vy - in.uav_y_m[i]).square();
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
                    if (o != i) interference += CBlkMap(s.rx.data() + o * np + b);
            BlkMap sinr(s.sinr.data() + i * np + b);
            sinr = models::sinr<Blk>(CBlkMap(s.rx.data() + i * np + b), interference, k.ch.noise_w);
            // Evaluated once: a lazy expression would see `best` after its update.
            const Eigen::Array<bool, block, 1> take = (CBlkMap(s.d_hor.data() + i * np + b) <= k.range_m) && (sinr > best);
            best = take.select(sinr, best);
            best_index = take.select(Blk::Constant(static_cast<double>(i)), best_index);
        }
        BlkMap(s.best.data() + b) = (best_index < 0.0).select(Blk::Ones(), best);
        BlkMap(s.best_index.data() + b) = best_index;
    }
}

// D13, D14, D22 over one block of links with SINR `sinr`, squared 3-D
// distance `d2` and sojourn times s1, s2 of their UAV.
struct LinkBlock {
    Blk rate, energy, w1, w2;
};
void link_block(const Derived& k, const Blk& sinr, const Blk& d2, const Blk& s1, const Blk& s2, LinkBlock& o) {
    o.rate = shannon_rate_bps(sinr, k.ch.bandwidth_hz);
    // transmission_s of the link's four messages, with one division.
    const Blk per_bit = 1.0 / o.rate;
    const Blk message = k.message_bits * per_bit;
    o.energy = message_energy_j(message, k.ch.tx_power_w);
    const Blk prop = propagation_s<Blk>(d2.sqrt(), k.ch);
    o.w1 = request_delay_s<Blk>(prop, k.req1_bits * per_bit, s1, message);
    o.w2 = request_delay_s<Blk>(prop, k.req2_bits * per_bit, s2, message);
}

void queues(const Params& p, std::span<const std::uint32_t> vehicles, std::vector<Sojourn>& q) {
    q.resize(vehicles.size());
    for (std::size_t i = 0; i < vehicles.size(); ++i) q[i] = uav_queue(vehicles[i], p.queue);
}

// D15: sum over m != i of E_D2D_im; interferers of i -> m are the UAVs other
// than i and m.
void d2d_sums(const Derived& k, const StepInput& in, std::span<double> out) {
    const std::size_t U = k.uavs;
    double rx[16 * 16];
    std::vector<double> big;
    double* r = rx;
    if (U > 16) {
        big.resize(U * U);
        r = big.data();
    }
    for (std::size_t a = 0; a < U; ++a)
        for (std::size_t b = 0; b < U; ++b) {
            const double dx = in.uav_x_m[a] - in.uav_x_m[b], dy = in.uav_y_m[a] - in.uav_y_m[b],
                         dz = in.uav_z_m[a] - in.uav_z_m[b];
            r[a * U + b] = a == b ? 0.0 : d2d_received_power_w(dx * dx + dy * dy + dz * dz, k.ch);
        }
    for (std::size_t i = 0; i < U; ++i) {
        double sum = 0.0;
        for (std::size_t m = 0; m < U; ++m) {
            if (m == i) continue;
            double interference = 0.0;
            if (k.ch.interference)
                for (std::size_t o = 0; o < U; ++o)
                    if (o != i && o != m) interference += r[o * U + m];
            const double rate = shannon_rate_bps(sinr(r[i * U + m], interference, k.ch.noise_w), k.ch.bandwidth_hz);
            sum += message_energy_j(transmission_s(k.message_bits, rate), k.ch.tx_power_w);
        }
        out[i] = sum;
    }
}

// D8: each vehicle's serving UAV from the links pass (-1 when in no UAV's
// range) and the number each UAV serves.
void assign_serving(const detail::StepScratch& s, std::size_t n, std::size_t U, std::vector<std::int32_t>& serving,
                    std::vector<std::uint32_t>& vehicles) {
    fit(serving, n);
    fit(vehicles, U);
    std::fill(vehicles.begin(), vehicles.end(), 0u);
    for (std::size_t j = 0; j < n; ++j) {
        serving[j] = static_cast<std::int32_t>(s.best_index[j]);
        if (serving[j] >= 0) ++vehicles[static_cast<std::size_t>(serving[j])];
    }
}

} // namespace

void evaluate_step(const Params& p, const StepInput& in, StepResult& out) {
    check_sizes(in);
    const Derived k = derive(p, in.uav_x_m.size());
    const std::size_t n = in.vehicle_x_m.size(), np = padded(n), U = k.uavs;
    auto& s = out.scratch;
    links_pass(k, in, s);
    assign_serving(s, n, U, out.serving, out.vehicles);
    out.uncovered = static_cast<std::uint32_t>(std::count(out.serving.begin(), out.serving.end(), -1));
    fit(out.in_range, U);
    std::fill(out.in_range.begin(), out.in_range.end(), 0u);
    for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < U; ++i) out.in_range[i] += s.d_hor[i * np + j] <= k.range_m;
    auto& q = s.queues;
    queues(p, out.vehicles, q);

    fit(out.sinr, n);
    fit(out.rate_bps, n);
    fit(out.d2v_energy_j, n);
    fit(out.delay1_s, n);
    fit(out.delay2_s, n);
    fit(out.delay_s, n);
    fit(out.miss, n);
    LinkBlock o;
    Blk d2, s1, s2;
    for (std::size_t b = 0; b < np; b += block) {
        const std::size_t m = std::min<std::size_t>(block, n - b);
        d2.setOnes();
        s1.setZero();
        s2.setZero();
        for (std::size_t j = 0; j < m; ++j) {
            const std::int32_t i = out.serving[b + j];
            if (i < 0) continue;
            d2[j] = s.d2[i * np + b + j];
            s1[j] = q[i].s1_s;
            s2[j] = q[i].s2_s;
        }
        const CBlkMap sinr(s.best.data() + b);
        link_block(k, sinr, d2, s1, s2, o);
        const Blk mean = arrival_weighted_mean(o.w1, o.w2, k.l1, k.l2);
        const Blk miss = deadline_miss_share(o.w1, o.w2, k.l1, k.l2, k.deadline_s);
        for (std::size_t j = 0; j < m; ++j) {
            const bool served = out.serving[b + j] >= 0;
            out.sinr[b + j] = served ? sinr[j] : nan;
            out.rate_bps[b + j] = served ? o.rate[j] : nan;
            out.d2v_energy_j[b + j] = served ? o.energy[j] : nan;
            out.delay1_s[b + j] = served ? o.w1[j] : nan;
            out.delay2_s[b + j] = served ? o.w2[j] : nan;
            out.delay_s[b + j] = served ? mean[j] : nan;
            out.miss[b + j] = served ? miss[j] : nan;
        }
    }

    // Per-UAV aggregates, summed in row order.
    for (auto* v : {&out.mean_delay_s, &out.mean_delay1_s, &out.mean_delay2_s, &out.miss_share,
                    &out.d2v_energy_sum_j, &out.mean_risky_time_s, &out.mean_blocking_time_s}) {
        fit(*v, U);
        std::fill(v->begin(), v->end(), 0.0);
    }
    const bool risky = !in.risky_time_s.empty(), blocking = !in.blocking_time_s.empty();
    for (std::size_t j = 0; j < n; ++j) {
        const std::int32_t i = out.serving[j];
        if (i < 0) continue;
        out.mean_delay_s[i] += out.delay_s[j];
        out.mean_delay1_s[i] += out.delay1_s[j];
        out.mean_delay2_s[i] += out.delay2_s[j];
        out.miss_share[i] += out.miss[j];
        out.d2v_energy_sum_j[i] += out.d2v_energy_j[j];
        if (risky) out.mean_risky_time_s[i] += in.risky_time_s[j];
        if (blocking) out.mean_blocking_time_s[i] += in.blocking_time_s[j];
    }
    fit(out.d2v_energy_mean_j, U);
    fit(out.d2d_energy_sum_j, U);
    fit(out.move_energy_j, U);
    fit(out.mean_energy_j, U);
    fit(out.sojourn1_s, U);
    fit(out.sojourn2_s, U);
    fit(out.load, U);
    fit(out.unstable, U);
    d2d_sums(k, in, out.d2d_energy_sum_j);
    for (std::size_t i = 0; i < U; ++i) {
        const double v = out.vehicles[i];
        const bool any = out.vehicles[i] > 0;
        out.mean_delay_s[i] = any ? out.mean_delay_s[i] / v : nan;
        out.mean_delay1_s[i] = any ? out.mean_delay1_s[i] / v : nan;
        out.mean_delay2_s[i] = any ? out.mean_delay2_s[i] / v : nan;
        out.miss_share[i] = any ? out.miss_share[i] / v : nan;
        out.mean_risky_time_s[i] = any && risky ? out.mean_risky_time_s[i] / v : nan;
        out.mean_blocking_time_s[i] = any && blocking ? out.mean_blocking_time_s[i] / v : nan;
        out.d2v_energy_mean_j[i] = d2v_energy_mean_j(out.d2v_energy_sum_j[i], out.vehicles[i]);
        out.move_energy_j[i] = in.move_energy_j[i];
        out.mean_energy_j[i] = mean_energy_j(out.d2v_energy_mean_j[i], out.d2d_energy_sum_j[i], out.move_energy_j[i]);
        out.sojourn1_s[i] = q[i].s1_s;
        out.sojourn2_s[i] = q[i].s2_s;
        out.load[i] = q[i].load;
        out.unstable[i] = q[i].unstable;
    }
}

void evaluate_links(const Params& p, const StepInput& in, LinkResult& out) {
    check_sizes(in);
    const Derived k = derive(p, in.uav_x_m.size());
    const std::size_t n = in.vehicle_x_m.size(), np = padded(n), U = k.uavs;
    auto& s = out.scratch;
    links_pass(k, in, s);
    assign_serving(s, n, U, out.serving, out.vehicles);
    auto& q = s.queues;
    queues(p, out.vehicles, q);
    for (auto* v : {&out.sinr, &out.rate_bps, &out.d2v_energy_j, &out.delay1_s, &out.delay2_s}) fit(*v, U * n);
    fit(out.in_range, U * n);
    LinkBlock o;
    for (std::size_t i = 0; i < U; ++i) {
        const Blk s1 = Blk::Constant(q[i].s1_s), s2 = Blk::Constant(q[i].s2_s);
        for (std::size_t b = 0; b < np; b += block) {
            const std::size_t m = std::min<std::size_t>(block, n - b);
            const CBlkMap sinr(s.sinr.data() + i * np + b), d2(s.d2.data() + i * np + b);
            link_block(k, sinr, d2, s1, s2, o);
            const std::size_t at = i * n + b;
            for (std::size_t j = 0; j < m; ++j) {
                out.sinr[at + j] = sinr[j];
                out.rate_bps[at + j] = o.rate[j];
                out.d2v_energy_j[at + j] = o.energy[j];
                out.delay1_s[at + j] = o.w1[j];
                out.delay2_s[at + j] = o.w2[j];
                out.in_range[at + j] = s.d_hor[i * np + b + j] <= k.range_m;
            }
        }
    }
}

} // namespace davn::models
