// SPDX-License-Identifier: MIT
#pragma once

// UAV placements over a trace, D28-D29: any trajectory as a position per
// UAV per step, the motion it implies (heading and move energy), and the
// trajectory policies: the report's seeded ellipses, hover, random
// waypoints and a greedy coverage baseline.
//
// A policy is advanced step by step, in step order; all of them are
// deterministic (random-waypoint draws from the UAVs' D7 streams).

#include "models/params.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace davn::models {

// Every UAV's state at one step.
struct UavStates {
    std::vector<double> x_m, y_m, z_m;
    std::vector<std::int8_t> heading;    // D6, D28: +1 up, -1 down, 0 level (0 at t = 0)
    std::vector<double> move_energy_j;   // D17, D28: energy of the move into this step (0 at t = 0)

    std::size_t size() const noexcept { return x_m.size(); }
    void resize(std::size_t uavs);
};

// Positions of U UAVs over T steps, row-major: [t * U + i].
struct Positions {
    std::size_t uavs = 0;
    std::vector<double> x_m, y_m, z_m;

    std::size_t steps() const noexcept { return uavs == 0 ? 0 : x_m.size() / uavs; }
};

// D28: heading and move energy of each UAV over one step of `step_s`, from
// its previous and current positions: horizontal speed |dxy| / step_s in
// D17, heading the sign of dz. With `previous` empty (t = 0): heading 0,
// move energy 0.
void account_motion(const UavStates* previous, UavStates& current, double step_s, const Params& p);

// A placement advanced step by step.
class Placement {
public:
    virtual ~Placement() = default;
    virtual std::size_t uavs() const noexcept = 0;
    // The UAVs' states at step t, for t = 0, 1, 2, ... in order; the step's
    // vehicle positions are what a traffic-aware policy (greedy) reacts to.
    virtual void next(std::uint64_t t, std::span<const double> vehicle_x_m, std::span<const double> vehicle_y_m,
                      UavStates& out) = 0;
};

// The placement the config's trajectory.policy names, for a trace of
// `steps` steps with dataset seed `seed`; davn::Error for policy file,
// whose positions are given (replay_positions).
std::unique_ptr<Placement> make_placement(const Params& p, std::uint64_t seed, std::uint64_t steps);

// A placement that replays given positions (a trajectory file), with
// heading and move energy by D28.
std::unique_ptr<Placement> replay_positions(Positions positions, const Params& p);

// D29 hover points: trajectory.hover_x_m/_y_m, or when those are empty the
// ring (radius 637 m) at angles 360 i / U degrees, i = 0 .. U-1.
void hover_points(const Params& p, std::size_t uavs, std::vector<double>& x_m, std::vector<double>& y_m);

} // namespace davn::models
