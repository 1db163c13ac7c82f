// SPDX-License-Identifier: MIT
#include "pipeline/statistics.hpp"

#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <limits>

namespace davn::pipeline {

double student_t_quantile(double p, std::size_t dof) {
    const boost::math::students_t t(static_cast<double>(dof));
    return boost::math::quantile(t, p);
}

MeanInterval mean_interval(std::span<const double> values) {
    MeanInterval m;
    m.n = values.size();
    m.half_width = std::numeric_limits<double>::quiet_NaN();
    if (m.n == 0) {
        m.mean = std::numeric_limits<double>::quiet_NaN();
        return m;
    }
    double sum = 0.0;
    for (const double v : values) sum += v;
    m.mean = sum / static_cast<double>(m.n);
    if (m.n < 2 || !std::isfinite(m.mean)) return m;
    double squares = 0.0;
    for (const double v : values) squares += (v - m.mean) * (v - m.mean);
    const double s = std::sqrt(squares / static_cast<double>(m.n - 1));
    m.half_width = student_t_quantile(0.975, m.n - 1) * s / std::sqrt(static_cast<double>(m.n));
    return m;
}

} // namespace davn::pipeline
