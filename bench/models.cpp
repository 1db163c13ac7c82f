// SPDX-License-Identifier: MIT
// Step-kernel throughput: vehicle-UAV link evaluations per second on one
// core over many different steps (a 1 h trace of 300 vehicles on the ring,
// 9000 steps, 4 UAVs on their trajectories), plus the other per-replay costs.

#include "models/params.hpp"
#include "models/rng.hpp"
#include "models/safety.hpp"
#include "models/step.hpp"
#include "models/trajectory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

using namespace davn::models;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of this thread: on a shared machine it is less disturbed by
// other processes than wall time.
double thread_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

} // namespace

int main() {
    const Params p;
    validate(p);
    const std::size_t steps = 9000, n = 300, U = uav_count(p);

    // Vehicles: random lanes and phases on the ring (D1: radius 637 m,
    // lanes 3.2 m apart), each moving at its own speed, so every step differs.
    std::vector<double> vx(steps * n), vy(steps * n), speed(n), phase(n), radius(n);
    auto rng = uav_stream(12345, 99);
    for (std::size_t j = 0; j < n; ++j) {
        phase[j] = rng.next_double() * 2.0 * std::numbers::pi;
        radius[j] = 637.0 + 3.2 * std::floor(rng.next_double() * 3.0);
        speed[j] = 20.0 + 10.0 * rng.next_double();
    }
    for (std::size_t t = 0; t < steps; ++t)
        for (std::size_t j = 0; j < n; ++j) {
            const double a = phase[j] + speed[j] * 0.4 * static_cast<double>(t) / radius[j];
            vx[t * n + j] = radius[j] * std::cos(a);
            vy[t * n + j] = radius[j] * std::sin(a);
        }

    auto t0 = std::chrono::steady_clock::now();
    std::vector<Trajectory> traj;
    for (std::size_t i = 0; i < U; ++i) traj.push_back(uav_trajectory(p, i, 1, steps));
    const double traj_s = seconds_since(t0);

    std::vector<double> ux(steps * U), uy(steps * U), uz(steps * U), ue(steps * U);
    for (std::size_t t = 0; t < steps; ++t)
        for (std::size_t i = 0; i < U; ++i) {
            ux[t * U + i] = traj[i].x_m[t];
            uy[t * U + i] = traj[i].y_m[t];
            uz[t * U + i] = traj[i].z_m[t];
            ue[t * U + i] = traj[i].move_energy_j[t];
        }
    auto input = [&](std::size_t t) {
        StepInput in;
        in.vehicle_x_m = {vx.data() + t * n, n};
        in.vehicle_y_m = {vy.data() + t * n, n};
        in.uav_x_m = {ux.data() + t * U, U};
        in.uav_y_m = {uy.data() + t * U, U};
        in.uav_z_m = {uz.data() + t * U, U};
        in.move_energy_j = {ue.data() + t * U, U};
        return in;
    };

    double checksum = 0.0;
    // Best of three passes over all 9000 steps.
    double links_s = 1e30, step_s = 1e30, links_cpu = 1e30, step_cpu = 1e30;
    LinkResult lr;
    StepResult sr;
    for (int rep = 0; rep < 3; ++rep) {
        t0 = std::chrono::steady_clock::now();
        double c0 = thread_cpu_s();
        for (std::size_t t = 0; t < steps; ++t) {
            evaluate_links(p, input(t), lr);
            checksum += lr.delay2_s[t % (n * U)];
        }
        links_s = std::min(links_s, seconds_since(t0));
        links_cpu = std::min(links_cpu, thread_cpu_s() - c0);
        t0 = std::chrono::steady_clock::now();
        c0 = thread_cpu_s();
        for (std::size_t t = 0; t < steps; ++t) {
            evaluate_step(p, input(t), sr);
            checksum += sr.mean_energy_j[0];
        }
        step_s = std::min(step_s, seconds_since(t0));
        step_cpu = std::min(step_cpu, thread_cpu_s() - c0);
    }

    // Safety episodes over the same trace shape (every vehicle led by the next).
    std::vector<std::uint32_t> ids(n);
    std::vector<std::int64_t> leader(n);
    std::vector<double> sp(n), gap(n), lsp(n), rt(n), bt(n);
    std::vector<std::uint8_t> em(n);
    for (std::size_t j = 0; j < n; ++j) {
        ids[j] = static_cast<std::uint32_t>(j);
        leader[j] = static_cast<std::int64_t>((j + 1) % n);
        em[j] = j % 33 == 0;
    }
    t0 = std::chrono::steady_clock::now();
    SafetyState st;
    for (std::size_t t = 0; t < steps; ++t) {
        for (std::size_t j = 0; j < n; ++j) {
            sp[j] = speed[j] + static_cast<double>((t + j) % 7);
            lsp[j] = speed[(j + 1) % n] + static_cast<double>((t + j + 3) % 5);
            gap[j] = static_cast<double>((t * 7 + j * 13) % 120);
        }
        SafetyInput in{ids, sp, leader, gap, lsp, em};
        safety_step(static_cast<std::int64_t>(t), in, p.safety, 0.4, st, rt, bt);
        checksum += rt[t % n];
    }
    const double safety_s = seconds_since(t0);

    const double links = static_cast<double>(steps * n * U);
    std::printf("inputs: %zu steps x %zu vehicles x %zu UAVs = %.1f M links (checksum %.6g)\n", steps, n, U,
                links / 1e6, checksum);
    std::printf("evaluate_links (SINR, rate, D2V energy, both delay classes on every link): "
                "%.3f s wall, %.3f s CPU: %.1f M links/s (wall), %.1f M links/s (CPU)\n",
                links_s, links_cpu, links / links_s / 1e6, links / links_cpu / 1e6);
    std::printf("evaluate_step (serving choice, per-vehicle and per-UAV outputs, D2D, queue): "
                "%.3f s wall, %.3f s CPU for %zu steps: %.1f M links/s (wall), %.1f M links/s (CPU)\n",
                step_s, step_cpu, steps, links / step_s / 1e6, links / step_cpu / 1e6);
    std::printf("uav_trajectory: %.3f s for %zu UAVs x %zu steps\n", traj_s, U, steps);
    std::printf("safety_step: %.3f s for %zu steps x %zu vehicles\n", safety_s, steps, n);

    // Each path of the step kernel against the reference (the kernel before
    // the lanes), in turn, five rounds: the ratio of each round's pair, and
    // their median (target: the path evaluate_step takes >= 2.5x).
    const auto paths = supported_isas();
    std::vector<std::vector<double>> cpu(paths.size());
    for (int round = 0; round < 5; ++round)
        for (std::size_t k = 0; k < paths.size(); ++k) {
            const double c0 = thread_cpu_s();
            for (std::size_t t = 0; t < steps; ++t) {
                evaluate_step(p, input(t), sr, paths[k]);
                checksum += sr.mean_energy_j[0];
            }
            cpu[k].push_back(thread_cpu_s() - c0);
        }
    for (std::size_t k = 0; k < paths.size(); ++k) {
        std::vector<double> ratio;
        for (int round = 0; round < 5; ++round) ratio.push_back(cpu[0][round] / cpu[k][round]);
        auto sorted = cpu[k];
        std::sort(sorted.begin(), sorted.end());
        std::sort(ratio.begin(), ratio.end());
        std::printf("kernel path %-9s: %.3f s CPU (median of 5) for %zu steps, %.2fx the reference (pairs %.2f-%.2f)%s\n",
                    std::string(isa_name(paths[k])).c_str(), sorted[2], steps, ratio[2], ratio[0], ratio[4],
                    paths[k] == active_isa() ? ", the default" : "");
    }
    std::printf("(checksum %.6g)\n", checksum);
    return 0;
}
