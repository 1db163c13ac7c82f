// SPDX-License-Identifier: MIT
#pragma once

// UAV trajectories, report §3.2, D4-D7: constant-speed, arc-length-exact
// motion along a (possibly rotated) ellipse, a bounded vertical random walk,
// and the move energy of each step (D17).

#include "models/params.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace davn::models {

// One UAV's ellipse, parametrised by its eccentric angle phi:
//   (x, y) = C + R(rotation) (a cos phi, b sin phi), counter-clockwise.
// Arc length s(phi) is computed with a cumulative table of 8-point
// Gauss-Legendre panels and inverted by Newton's method (relative error far
// below 1e-9).
class Ellipse {
public:
    Ellipse(double cx_m, double cy_m, double a_m, double b_m, double rotation_deg);

    double perimeter_m() const noexcept { return m_perimeter; }
    // Arc length from phi = 0 to phi in [0, 2 pi].
    double arc_length_m(double phi) const noexcept;
    // The phi in [0, 2 pi) whose arc length from phi = 0 is s (any s >= 0;
    // whole laps are removed).
    double phase_at(double s_m) const noexcept;
    void point(double phi, double& x_m, double& y_m) const noexcept;

private:
    double speed(double phi) const noexcept; // |d(x,y)/dphi|
    double integrate(double from, double to) const noexcept;

    double m_cx, m_cy, m_a, m_b, m_cos, m_sin;
    std::vector<double> m_cumulative; // arc length at panel edges k * 2 pi / panels
    double m_perimeter = 0;
};

struct Trajectory {
    std::vector<double> x_m, y_m, z_m;  // position at each step
    std::vector<double> phase_rad;      // eccentric angle, in [0, 2 pi)
    std::vector<std::int8_t> heading;   // D6: +1 moved up, -1 moved down, 0 stayed
    std::vector<double> move_energy_j;  // D17: energy of the move into step t (0 at t = 0)
};

// D4-D7 for UAV `uav` (0-based) over `steps` steps of params.scenario.step_s,
// with its random stream uav_stream(seed, uav) from models/rng.hpp.
// Position t is reached after flying t * v * step_s along the ellipse from
// phase 0. At each t >= 1 one uniform u is drawn; up if u < p_up, else down;
// the move is made only if the new height stays in [z_min, z_max].
// Heights are z0 + k dz for an integer level k, so no rounding drifts.
Trajectory uav_trajectory(const Params& p, std::size_t uav, std::uint64_t seed, std::size_t steps);

} // namespace davn::models
