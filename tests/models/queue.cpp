// SPDX-License-Identifier: MIT
#include "models/queue.hpp"
#include "models/rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <deque>
#include <limits>

using namespace davn::models;
using Catch::WithinRel;

TEST_CASE("service moments (D19, D20)", "[models][queue]") {
    QueueParams q;
    const auto m = service_moments(q);
    // Report §4: E[B1] = 512 * 8 / (2.15 GHz * 4) = 4.763e-7 s, E[B2] = 32 * 8 / 8.6e9 = 2.977e-8 s
    CHECK_THAT(m.b1_s, WithinRel(4.763e-7, 1e-4));
    CHECK_THAT(m.b1_s, WithinRel(4096.0 / 8.6e9, 1e-15));
    CHECK_THAT(m.b2_s, WithinRel(2.977e-8, 1e-4));
    // D20: exponential E[B^2] = 2 E[B]^2, constant E[B^2] = E[B]^2
    CHECK_THAT(m.b1_sq_s2, WithinRel(2.0 * m.b1_s * m.b1_s, 1e-15));
    CHECK_THAT(m.b2_sq_s2, WithinRel(m.b2_s * m.b2_s, 1e-15));
    q.service = ServiceModel::rate; // mu = 250 /s
    const auto r = service_moments(q);
    CHECK_THAT(r.b1_s, WithinRel(0.004, 1e-15));
    CHECK_THAT(r.b2_s, WithinRel(0.004, 1e-15));
}

TEST_CASE("sojourn times, hand-calculated rows (D21)", "[models][queue]") {
    QueueParams q;
    // Rows computed by hand (python3) from the D21 formulas.
    struct Row { ServiceModel service; QueueDiscipline d; std::size_t n; double s1, s2; };
    const Row rows[] = {
        {ServiceModel::soc, QueueDiscipline::preemptive, 100, 4.762836066457042e-07, 2.9772373136108272e-08},
        {ServiceModel::soc, QueueDiscipline::nonpreemptive, 100, 4.7628371740933366e-07, 2.9772089581216875e-08},
        {ServiceModel::rate, QueueDiscipline::preemptive, 50, 0.004166666666666667, 0.006793478260869566},
        {ServiceModel::rate, QueueDiscipline::nonpreemptive, 50, 0.005208333333333334, 0.0066268115942028985},
    };
    for (const auto& r : rows) {
        q.service = r.service;
        q.discipline = r.d;
        const auto s = uav_queue(r.n, q);
        CHECK_FALSE(s.unstable);
        CHECK_THAT(s.s1_s, WithinRel(r.s1, 1e-12));
        CHECK_THAT(s.s2_s, WithinRel(r.s2, 1e-12));
    }
}

TEST_CASE("empty and unstable queues (D21)", "[models][queue]") {
    QueueParams q;
    // Zero served vehicles: sojourn = service time, load 0.
    const auto e = uav_queue(0, q);
    CHECK(e.load == 0.0);
    CHECK_THAT(e.s1_s, WithinRel(4096.0 / 8.6e9, 1e-15));
    CHECK_THAT(e.s2_s, WithinRel(256.0 / 8.6e9, 1e-15));
    // mu = 250: load = 2.7 n / 250 >= 1 from n = 93 (D19: unstable above about 93 vehicles).
    q.service = ServiceModel::rate;
    CHECK_FALSE(uav_queue(92, q).unstable);
    const auto u = uav_queue(93, q);
    CHECK(u.unstable);
    CHECK_THAT(u.load, WithinRel(93 * 2.7 / 250.0, 1e-14));
    CHECK(std::isinf(u.s1_s));
    CHECK(std::isinf(u.s2_s));
    q.discipline = QueueDiscipline::nonpreemptive;
    CHECK(uav_queue(93, q).unstable);
}

namespace {

// Discrete-event simulation of a single server with two Poisson classes:
// class 1 exponential service (mean b1), class 2 constant service b2; FIFO
// within a class; class 1 has priority, preempting (resume) or not.
struct SimResult { double s1 = 0, s2 = 0; };

// Runs for `horizon` time units; customers arriving in the first 5 % are
// not counted (warm-up).
SimResult simulate(double l1, double l2, double b1, double b2, bool preemptive, double horizon,
                   std::uint64_t seed) {
    auto rng = uav_stream(seed, 0);
    const auto expo = [&](double mean) { return -mean * std::log(1.0 - rng.next_double()); };
    struct Job { double arrival, remaining; };
    std::deque<Job> q[2];
    double t = 0.0;
    double next_arrival[2] = {expo(1.0 / l1), expo(1.0 / l2)};
    int serving = -1; // class index of the job at the front being served
    double sum[2] = {0, 0};
    std::size_t count[2] = {0, 0};
    const double warmup = horizon / 20.0;
    const auto pick = [&] {
        if (!q[0].empty()) return 0;
        if (!q[1].empty()) return 1;
        return -1;
    };
    while (t < horizon) {
        const double completion = serving >= 0 ? t + q[serving].front().remaining : std::numeric_limits<double>::infinity();
        const double next = std::min({next_arrival[0], next_arrival[1], completion});
        if (serving >= 0) q[serving].front().remaining -= next - t;
        t = next;
        if (next == completion) {
            const Job j = q[serving].front();
            q[serving].pop_front();
            if (j.arrival >= warmup) {
                sum[serving] += t - j.arrival;
                ++count[serving];
            }
            serving = pick();
        } else {
            const int k = next == next_arrival[0] ? 0 : 1;
            q[k].push_back({t, k == 0 ? expo(b1) : b2});
            next_arrival[k] = t + expo(k == 0 ? 1.0 / l1 : 1.0 / l2);
            if (serving < 0 || (preemptive && k == 0)) serving = pick();
        }
    }
    return {sum[0] / static_cast<double>(count[0]), sum[1] / static_cast<double>(count[1])};
}

} // namespace

TEST_CASE("sojourn formulas against a discrete-event simulation (D21)", "[models][queue][simulation]") {
    // Time unit = E[B1]. Rows: (rho1, rho2, E[B2]/E[B1]); the last row uses
    // the report's ratios (lambda2/lambda1 = 12.5, E[B2]/E[B1] = 1/16, so
    // rho2/rho1 = 12.5/16) at load 0.6.
    struct Row { double rho1, rho2, b2; };
    const Row rows[] = {
        {0.1, 0.2, 0.5}, {0.3, 0.3, 1.0}, {0.2, 0.7, 0.5}, {0.5, 0.4, 2.0}, {0.45, 0.45, 1.0},
        {0.6 * 16.0 / 28.5, 0.6 * 12.5 / 28.5, 1.0 / 16.0},
    };
    // Simulated time fixes the number of independent busy cycles: at load
    // 0.9 this gives well under 1 % standard error ((lambda1 + lambda2) * horizon
    // = 2.0-6.4 M customers per row, 18.2 M in the last one).
    const double horizon = 4.0e6;
    for (const bool preemptive : {true, false}) {
        std::uint64_t seed = preemptive ? 100 : 200;
        for (const auto& r : rows) {
            const double b1 = 1.0, l1 = r.rho1 / b1, l2 = r.rho2 / r.b2;
            const ServiceMoments m{b1, 2.0 * b1 * b1, r.b2, r.b2 * r.b2};
            const auto f = sojourn(l1, l2, m, preemptive ? QueueDiscipline::preemptive : QueueDiscipline::nonpreemptive);
            const auto s = simulate(l1, l2, b1, r.b2, preemptive, horizon, ++seed);
            INFO("preemptive " << preemptive << " rho1 " << r.rho1 << " rho2 " << r.rho2 << " sim " << s.s1
                               << " " << s.s2 << " formula " << f.s1_s << " " << f.s2_s);
            CHECK_THAT(s.s1, WithinRel(f.s1_s, 0.03));
            CHECK_THAT(s.s2, WithinRel(f.s2_s, 0.03));
        }
    }
}
