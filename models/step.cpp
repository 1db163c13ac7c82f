// SPDX-License-Identifier: MIT
#include "models/step.hpp"

#include "common/error.hpp"
#include "models/energy.hpp"
#include "models/queue.hpp"
#include "models/step_kernel.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace davn::models {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
using detail::padded;

bool cpu_has(Isa isa);

const detail::Kernel& kernel_for(Isa isa) {
    if (!cpu_has(isa)) throw Error(fmt::format("cannot run the step kernel's {} path on this CPU", isa_name(isa)));
    switch (isa) {
    case Isa::reference: return detail::reference_kernel;
    case Isa::baseline: return detail::lanes_baseline;
#if defined(DAVN_LANES_X86)
    case Isa::avx2: return detail::lanes_avx2;
    case Isa::avx512: return detail::lanes_avx512;
#else
    case Isa::avx2:
    case Isa::avx512: break;
#endif
    }
    throw Error(fmt::format("the step kernel has no {} path in this build", isa_name(isa)));
}

bool cpu_has(Isa isa) {
    switch (isa) {
    case Isa::reference:
    case Isa::baseline: return true;
#if defined(DAVN_LANES_X86)
    case Isa::avx2: return __builtin_cpu_supports("avx2");
    case Isa::avx512: return __builtin_cpu_supports("avx512f");
#else
    case Isa::avx2:
    case Isa::avx512: return false;
#endif
    }
    return false;
}

// DAVN_ISA when set (checked against the CPU), else the fastest path the CPU has.
Isa choose_isa() {
    if (const char* env = std::getenv("DAVN_ISA"); env != nullptr && *env != '\0') {
        for (Isa isa : {Isa::reference, Isa::baseline, Isa::avx2, Isa::avx512})
            if (isa_name(isa) == env) {
                if (!cpu_has(isa))
                    throw Error(fmt::format("cannot use DAVN_ISA={}: this CPU or build has no {} path (it has: {})",
                                            env, env, fmt::join(supported_isa_names(), ", ")));
                return isa;
            }
        throw Error(fmt::format("cannot use DAVN_ISA={}: use reference, baseline, avx2 or avx512", env));
    }
    for (Isa isa : {Isa::avx512, Isa::avx2})
        if (cpu_has(isa)) return isa;
    // Two SSE2 lanes run slower than the reference's blocks of 16: the same
    // bits, sooner.
    return Isa::reference;
}

detail::KernelConstants derive(const Params& p, std::size_t uavs) {
    detail::KernelConstants d;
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

// Pass 1 into the scratch arrays, and D8's serving UAV and counts.
void links_pass(const detail::Kernel& kernel, const detail::KernelConstants& k, const StepInput& in,
                detail::StepScratch& s, std::vector<std::int32_t>& serving, std::vector<std::uint32_t>& vehicles,
                std::vector<std::uint32_t>& in_range) {
    const std::size_t n = in.vehicle_x_m.size(), np = padded(n), U = k.uavs;
    for (auto* v : {&s.d_hor, &s.d2, &s.rx, &s.sinr}) fit(*v, U * np);
    fit(s.best, np);
    fit(s.best_index, np);
    fit(serving, n);
    fit(vehicles, U);
    fit(in_range, U);
    kernel.links(k, {in.vehicle_x_m.data(), in.vehicle_y_m.data(), n, in.uav_x_m.data(), in.uav_y_m.data(),
                     in.uav_z_m.data(), s.d_hor.data(), s.d2.data(), s.rx.data(), s.sinr.data(), s.best.data(),
                     s.best_index.data(), serving.data(), vehicles.data(), in_range.data()});
}

void queues(const Params& p, std::span<const std::uint32_t> vehicles, std::vector<Sojourn>& q) {
    q.resize(vehicles.size());
    for (std::size_t i = 0; i < vehicles.size(); ++i) q[i] = uav_queue(vehicles[i], p.queue);
}

// D15: sum over m != i of E_D2D_im; interferers of i -> m are the UAVs other
// than i and m.
void d2d_sums(const detail::KernelConstants& k, const StepInput& in, std::span<double> out) {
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

} // namespace

void evaluate_step(const Params& p, const StepInput& in, StepResult& out) {
    evaluate_step(p, in, out, active_isa());
}

void evaluate_step(const Params& p, const StepInput& in, StepResult& out, Isa isa) {
    check_sizes(in);
    const detail::Kernel& kernel = kernel_for(isa);
    const detail::KernelConstants k = derive(p, in.uav_x_m.size());
    const std::size_t n = in.vehicle_x_m.size(), U = k.uavs;
    auto& s = out.scratch;
    links_pass(kernel, k, in, s, out.serving, out.vehicles, out.in_range);
    std::uint32_t served = 0;
    for (std::size_t i = 0; i < U; ++i) served += out.vehicles[i];
    out.uncovered = static_cast<std::uint32_t>(n) - served;
    auto& q = s.queues;
    queues(p, out.vehicles, q);
    fit(s.link_s1, U);
    fit(s.link_s2, U);
    for (std::size_t i = 0; i < U; ++i) {
        s.link_s1[i] = q[i].s1_s;
        s.link_s2[i] = q[i].s2_s;
    }
    for (auto* v : {&out.sinr, &out.rate_bps, &out.d2v_energy_j, &out.delay1_s, &out.delay2_s, &out.delay_s, &out.miss})
        fit(*v, n);
    kernel.served(k, {s.best.data(), s.best_index.data(), s.d2.data(), s.link_s1.data(), s.link_s2.data(), n,
                      out.sinr.data(), out.rate_bps.data(), out.d2v_energy_j.data(), out.delay1_s.data(),
                      out.delay2_s.data(), out.delay_s.data(), out.miss.data()});

    // Per-UAV aggregates, summed in row order.
    for (auto* v : {&out.mean_delay_s, &out.mean_delay1_s, &out.mean_delay2_s, &out.miss_share,
                    &out.d2v_energy_sum_j, &out.mean_risky_time_s, &out.mean_blocking_time_s}) {
        fit(*v, U);
        std::fill(v->begin(), v->end(), 0.0);
    }
    const bool risky = !in.risky_time_s.empty(), blocking = !in.blocking_time_s.empty();
    kernel.sums(k, {out.serving.data(),
                    n,
                    {out.delay_s.data(), out.delay1_s.data(), out.delay2_s.data(), out.miss.data(),
                     out.d2v_energy_j.data(), risky ? in.risky_time_s.data() : nullptr,
                     blocking ? in.blocking_time_s.data() : nullptr},
                    {out.mean_delay_s.data(), out.mean_delay1_s.data(), out.mean_delay2_s.data(),
                     out.miss_share.data(), out.d2v_energy_sum_j.data(), out.mean_risky_time_s.data(),
                     out.mean_blocking_time_s.data()}});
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
    evaluate_links(p, in, out, active_isa());
}

void evaluate_links(const Params& p, const StepInput& in, LinkResult& out, Isa isa) {
    check_sizes(in);
    const detail::Kernel& kernel = kernel_for(isa);
    const detail::KernelConstants k = derive(p, in.uav_x_m.size());
    const std::size_t n = in.vehicle_x_m.size(), np = padded(n), U = k.uavs;
    auto& s = out.scratch;
    std::vector<std::uint32_t>& in_range = s.in_range;
    links_pass(kernel, k, in, s, out.serving, out.vehicles, in_range);
    auto& q = s.queues;
    queues(p, out.vehicles, q);
    for (auto* v : {&out.sinr, &out.rate_bps, &out.d2v_energy_j, &out.delay1_s, &out.delay2_s}) fit(*v, U * n);
    fit(out.in_range, U * n);
    for (auto* v : {&s.rate, &s.energy, &s.w1, &s.w2}) fit(*v, np);
    for (std::size_t i = 0; i < U; ++i) {
        kernel.link_row(k, {s.sinr.data() + i * np, s.d2.data() + i * np, q[i].s1_s, q[i].s2_s, np, s.rate.data(),
                            s.energy.data(), s.w1.data(), s.w2.data()});
        const std::size_t at = i * n;
        for (std::size_t j = 0; j < n; ++j) {
            out.sinr[at + j] = s.sinr[i * np + j];
            out.rate_bps[at + j] = s.rate[j];
            out.d2v_energy_j[at + j] = s.energy[j];
            out.delay1_s[at + j] = s.w1[j];
            out.delay2_s[at + j] = s.w2[j];
            out.in_range[at + j] = s.d_hor[i * np + j] <= k.range_m;
        }
    }
}

std::string_view isa_name(Isa isa) noexcept {
    switch (isa) {
    case Isa::reference: return "reference";
    case Isa::baseline: return "baseline";
    case Isa::avx2: return "avx2";
    case Isa::avx512: return "avx512";
    }
    return "?";
}

std::vector<Isa> supported_isas() {
    std::vector<Isa> out;
    for (Isa isa : {Isa::reference, Isa::baseline, Isa::avx2, Isa::avx512})
        if (cpu_has(isa)) out.push_back(isa);
    return out;
}

std::vector<std::string_view> supported_isa_names() {
    std::vector<std::string_view> out;
    for (Isa isa : supported_isas()) out.push_back(isa_name(isa));
    return out;
}

Isa active_isa() {
    static const Isa isa = choose_isa();
    return isa;
}

} // namespace davn::models
