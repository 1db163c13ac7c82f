// SPDX-License-Identifier: MIT
#include "models/trajectory.hpp"

#include "models/energy.hpp"
#include "models/rng.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace davn::models {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr int panels = 1024;

// 8-point Gauss-Legendre nodes and weights on [-1, 1] (positive half).
constexpr double gl_x[4] = {0.1834346424956498049394761, 0.5255324099163289858177390,
                            0.7966664774136267395915539, 0.9602898564975362316835609};
constexpr double gl_w[4] = {0.3626837833783619829651504, 0.3137066458778872873379622,
                            0.2223810344533744705443560, 0.1012285362903762591525314};

} // namespace

Ellipse::Ellipse(double cx, double cy, double a, double b, double rotation_deg)
    : m_cx(cx), m_cy(cy), m_a(a), m_b(b) {
    const double r = rotation_deg * (std::numbers::pi / 180.0);
    m_cos = std::cos(r);
    m_sin = std::sin(r);
    m_cumulative.resize(panels + 1);
    m_cumulative[0] = 0.0;
    for (int k = 0; k < panels; ++k)
        m_cumulative[k + 1] = m_cumulative[k] + integrate(two_pi * k / panels, two_pi * (k + 1) / panels);
    m_perimeter = m_cumulative[panels];
}

double Ellipse::speed(double phi) const noexcept {
    const double s = std::sin(phi), c = std::cos(phi);
    return std::sqrt(m_a * m_a * s * s + m_b * m_b * c * c);
}

double Ellipse::integrate(double from, double to) const noexcept {
    const double mid = 0.5 * (from + to), half = 0.5 * (to - from);
    double sum = 0.0;
    for (int i = 0; i < 4; ++i)
        sum += gl_w[i] * (speed(mid - half * gl_x[i]) + speed(mid + half * gl_x[i]));
    return sum * half;
}

double Ellipse::arc_length_m(double phi) const noexcept {
    const double pos = std::clamp(phi / two_pi * panels, 0.0, static_cast<double>(panels));
    const int k = std::min(static_cast<int>(pos), panels - 1);
    return m_cumulative[k] + integrate(two_pi * k / panels, phi);
}

double Ellipse::phase_at(double s) const noexcept {
    s = std::fmod(s, m_perimeter);
    if (s < 0.0) s += m_perimeter;
    // Panel holding s, then Newton on s(phi) - s within it (s' = speed > 0).
    const auto it = std::upper_bound(m_cumulative.begin(), m_cumulative.end(), s);
    const int k = std::clamp(static_cast<int>(it - m_cumulative.begin()) - 1, 0, panels - 1);
    const double lo = two_pi * k / panels, hi = two_pi * (k + 1) / panels;
    double phi = lo + (s - m_cumulative[k]) / speed(lo);
    phi = std::clamp(phi, lo, hi);
    for (int iter = 0; iter < 20; ++iter) {
        const double f = m_cumulative[k] + integrate(lo, phi) - s;
        const double step = f / speed(phi);
        phi -= step;
        if (std::abs(step) <= 1e-15 * two_pi) break;
    }
    if (phi >= two_pi) phi -= two_pi;
    if (phi < 0.0) phi += two_pi;
    return phi;
}

void Ellipse::point(double phi, double& x, double& y) const noexcept {
    const double u = m_a * std::cos(phi), v = m_b * std::sin(phi);
    x = m_cx + m_cos * u - m_sin * v;
    y = m_cy + m_sin * u + m_cos * v;
}

Trajectory uav_trajectory(const Params& p, std::size_t uav, std::uint64_t seed, std::size_t steps) {
    const auto& t = p.trajectory;
    const Ellipse ellipse(t.center_x_m[uav], t.center_y_m[uav], t.semi_axis_a_m[uav],
                          t.semi_axis_b_m[uav], t.rotation_deg[uav]);
    const double step_s = p.scenario.step_s;
    const double v = p.uav.speeds_kmh[uav] / 3.6;
    const double dz = t.vertical_speed_kmh / 3.6 * step_s;
    auto rng = uav_stream(seed, uav);

    Trajectory out;
    out.x_m.resize(steps);
    out.y_m.resize(steps);
    out.z_m.resize(steps);
    out.phase_rad.resize(steps);
    out.heading.resize(steps);
    out.move_energy_j.resize(steps);
    long level = 0;
    for (std::size_t i = 0; i < steps; ++i) {
        const double phi = ellipse.phase_at(static_cast<double>(i) * v * step_s);
        out.phase_rad[i] = phi;
        ellipse.point(phi, out.x_m[i], out.y_m[i]);
        std::int8_t heading = 0;
        if (i >= 1) {
            const bool up = rng.next_double() < t.p_up;
            const long next = up ? level + 1 : level - 1;
            const double z_next = t.z0_m + static_cast<double>(next) * dz;
            if (dz > 0.0 && z_next >= t.z_min_m && z_next <= t.z_max_m) {
                level = next;
                heading = up ? 1 : -1;
            }
        }
        out.z_m[i] = t.z0_m + static_cast<double>(level) * dz;
        out.heading[i] = heading;
        out.move_energy_j[i] =
            i == 0 ? 0.0
                   : move_energy_j(v, out.z_m[i - 1], out.z_m[i], step_s, p.energy, p.uav.weight_n);
    }
    return out;
}

} // namespace davn::models
