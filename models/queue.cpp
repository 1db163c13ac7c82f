// SPDX-License-Identifier: MIT
#include "models/queue.hpp"

#include <limits>

namespace davn::models {

ServiceMoments service_moments(const QueueParams& q) noexcept {
    ServiceMoments m;
    if (q.service == ServiceModel::soc) {
        const double bits_per_s = static_cast<double>(q.soc_cores) * q.soc_clock_hz;
        m.b1_s = 8.0 * q.safety_size_bytes / bits_per_s;
        m.b2_s = 8.0 * q.state_size_bytes / bits_per_s;
    } else {
        m.b1_s = m.b2_s = 1.0 / q.service_rate_hz;
    }
    m.b1_sq_s2 = 2.0 * m.b1_s * m.b1_s;
    m.b2_sq_s2 = m.b2_s * m.b2_s;
    return m;
}

Sojourn sojourn(double lambda1, double lambda2, const ServiceMoments& m,
                QueueDiscipline discipline) noexcept {
    Sojourn s;
    const double rho1 = lambda1 * m.b1_s;
    const double rho2 = lambda2 * m.b2_s;
    s.load = rho1 + rho2;
    if (s.load >= 1.0) {
        s.unstable = true;
        s.s1_s = s.s2_s = std::numeric_limits<double>::infinity();
        return s;
    }
    const double w0 = (lambda1 * m.b1_sq_s2 + lambda2 * m.b2_sq_s2) / 2.0;
    if (discipline == QueueDiscipline::preemptive) {
        s.s1_s = m.b1_s + lambda1 * m.b1_sq_s2 / (2.0 * (1.0 - rho1));
        s.s2_s = m.b2_s / (1.0 - rho1) + w0 / ((1.0 - rho1) * (1.0 - rho1 - rho2));
    } else {
        s.s1_s = m.b1_s + w0 / (1.0 - rho1);
        s.s2_s = m.b2_s + w0 / ((1.0 - rho1) * (1.0 - rho1 - rho2));
    }
    return s;
}

Sojourn uav_queue(std::size_t vehicles, const QueueParams& q) noexcept {
    const double n = static_cast<double>(vehicles);
    return sojourn(q.safety_rate_per_vehicle_hz * n, q.state_rate_per_vehicle_hz * n,
                   service_moments(q), q.discipline);
}

} // namespace davn::models
