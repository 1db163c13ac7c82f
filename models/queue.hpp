// SPDX-License-Identifier: MIT
#pragma once

// The two-class priority M/G/1 queue at each UAV, report §1.2, D19-D21.
// Class 1 = safety messages (Poisson, exponential service), class 2 =
// vehicle state (constant service). Times in s, rates in 1/s.

#include "models/params.hpp"

#include <cstddef>

namespace davn::models {

struct ServiceMoments {
    double b1_s = 0;     // E[B1]
    double b1_sq_s2 = 0; // E[B1^2] = 2 E[B1]^2 (exponential)
    double b2_s = 0;     // E[B2]
    double b2_sq_s2 = 0; // E[B2^2] = E[B2]^2 (constant)
};

// D19-D20: soc: E[Bk] = 8 s_k / (cores * clock); rate: E[Bk] = 1 / mu.
ServiceMoments service_moments(const QueueParams& q) noexcept;

struct Sojourn {
    double s1_s = 0;  // mean sojourn (wait + service) of class 1
    double s2_s = 0;  // of class 2
    double load = 0;  // rho1 + rho2
    bool unstable = false; // load >= 1: s1 = s2 = +inf
};

// D21 for given arrival rates.
Sojourn sojourn(double lambda1_hz, double lambda2_hz, const ServiceMoments& m,
                QueueDiscipline discipline) noexcept;

// D19-D21 for a UAV serving `vehicles` vehicles (lambda_k = rate_k * vehicles).
Sojourn uav_queue(std::size_t vehicles, const QueueParams& q) noexcept;

} // namespace davn::models
