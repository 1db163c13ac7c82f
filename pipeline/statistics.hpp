// SPDX-License-Identifier: MIT
#pragma once

// Means over replicates (traffic seeds) with a 95 % confidence interval:
// Student's t interval, mean +- t(0.975, n - 1) * s / sqrt(n), s the sample
// standard deviation. The t quantile is Boost.Math's.

#include <cstddef>
#include <span>

namespace davn::pipeline {

struct MeanInterval {
    std::size_t n = 0;
    double mean = 0.0;
    double half_width = 0.0;  // NaN for n < 2, or when a value is not finite
    double low() const noexcept { return mean - half_width; }
    double high() const noexcept { return mean + half_width; }
};

// The t quantile of probability p for `dof` degrees of freedom (>= 1).
double student_t_quantile(double p, std::size_t dof);

// The mean of `values` and its 95 % interval. Values are summed in the
// given order, so the same values give the same bytes.
MeanInterval mean_interval(std::span<const double> values);

} // namespace davn::pipeline
