// SPDX-License-Identifier: MIT
#include "models/placement.hpp"

#include "common/error.hpp"
#include "models/energy.hpp"
#include "models/rng.hpp"
#include "models/trajectory.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace davn::models {

void UavStates::resize(std::size_t uavs) {
    x_m.resize(uavs);
    y_m.resize(uavs);
    z_m.resize(uavs);
    heading.resize(uavs);
    move_energy_j.resize(uavs);
}

void account_motion(const UavStates* previous, UavStates& current, double step_s, const Params& p) {
    for (std::size_t i = 0; i < current.size(); ++i) {
        if (previous == nullptr) {
            current.heading[i] = 0;
            current.move_energy_j[i] = 0.0;
            continue;
        }
        const double dz = current.z_m[i] - previous->z_m[i];
        const double v = std::hypot(current.x_m[i] - previous->x_m[i], current.y_m[i] - previous->y_m[i]) / step_s;
        current.heading[i] = dz > 0.0 ? 1 : dz < 0.0 ? -1 : 0;
        current.move_energy_j[i] = move_energy_j(v, previous->z_m[i], current.z_m[i], step_s, p.energy, p.uav.weight_n);
    }
}

void hover_points(const Params& p, std::size_t uavs, std::vector<double>& x_m, std::vector<double>& y_m) {
    const auto& t = p.trajectory;
    if (!t.hover_x_m.empty()) {
        x_m = t.hover_x_m;
        y_m = t.hover_y_m;
        return;
    }
    x_m.resize(uavs);
    y_m.resize(uavs);
    for (std::size_t i = 0; i < uavs; ++i) {
        const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(uavs);
        x_m[i] = t.hover_ring_radius_m * std::cos(a);
        y_m[i] = t.hover_ring_radius_m * std::sin(a);
    }
}

namespace {

// D4-D7: the report's ellipses and height walk, bit for bit as before
// (their move energy uses each UAV's nominal speed, D17).
class ReportPlacement final : public Placement {
public:
    ReportPlacement(const Params& p, std::uint64_t seed, std::uint64_t steps) {
        for (std::size_t i = 0; i < uav_count(p); ++i) {
            m_traj.push_back(uav_trajectory(p, i, seed, static_cast<std::size_t>(steps)));
        }
    }
    std::size_t uavs() const noexcept override { return m_traj.size(); }
    void next(std::uint64_t t, std::span<const double>, std::span<const double>, UavStates& out) override {
        out.resize(m_traj.size());
        for (std::size_t i = 0; i < m_traj.size(); ++i) {
            const auto& tr = m_traj[i];
            out.x_m[i] = tr.x_m[t];
            out.y_m[i] = tr.y_m[t];
            out.z_m[i] = tr.z_m[t];
            out.heading[i] = tr.heading[t];
            out.move_energy_j[i] = tr.move_energy_j[t];
        }
    }

private:
    std::vector<Trajectory> m_traj;
};

// A placement whose positions are known or computed step by step; heading
// and move energy follow by D28.
class MovingPlacement : public Placement {
public:
    explicit MovingPlacement(const Params& p) : m_params(p) {}
    void next(std::uint64_t t, std::span<const double> vx, std::span<const double> vy, UavStates& out) final {
        move(t, vx, vy, m_now);
        account_motion(t == 0 ? nullptr : &m_before, m_now, m_params.scenario.step_s, m_params);
        out = m_now;
        m_before = m_now;  // the next move starts from here
    }

protected:
    // Sets the positions at step t (`pos` holds those of step t - 1).
    virtual void move(std::uint64_t t, std::span<const double> vx, std::span<const double> vy, UavStates& pos) = 0;
    const Params& m_params;

private:
    UavStates m_before, m_now;
};

// Given positions (a trajectory file).
class GivenPlacement final : public MovingPlacement {
public:
    GivenPlacement(Positions pos, const Params& p) : MovingPlacement(p), m_pos(std::move(pos)) {}
    std::size_t uavs() const noexcept override { return m_pos.uavs; }

private:
    void move(std::uint64_t t, std::span<const double>, std::span<const double>, UavStates& pos) override {
        const auto U = m_pos.uavs;
        pos.resize(U);
        for (std::size_t i = 0; i < U; ++i) {
            pos.x_m[i] = m_pos.x_m[t * U + i];
            pos.y_m[i] = m_pos.y_m[t * U + i];
            pos.z_m[i] = m_pos.z_m[t * U + i];
        }
    }
    Positions m_pos;
};

// D29 hover: fixed points at height z0.
class HoverPlacement final : public MovingPlacement {
public:
    explicit HoverPlacement(const Params& p) : MovingPlacement(p) { hover_points(p, uav_count(p), m_x, m_y); }
    std::size_t uavs() const noexcept override { return m_x.size(); }

private:
    void move(std::uint64_t, std::span<const double>, std::span<const double>, UavStates& pos) override {
        pos.resize(m_x.size());
        for (std::size_t i = 0; i < m_x.size(); ++i) {
            pos.x_m[i] = m_x[i];
            pos.y_m[i] = m_y[i];
            pos.z_m[i] = m_params.trajectory.z0_m;
        }
    }
    std::vector<double> m_x, m_y;
};

// Moves (x, y) toward (tx, ty) by at most `reach`; true when it arrives.
bool approach(double& x, double& y, double tx, double ty, double reach) {
    const double dx = tx - x, dy = ty - y, d = std::hypot(dx, dy);
    if (d <= reach) {
        x = tx;
        y = ty;
        return true;
    }
    x += dx / d * reach;
    y += dy / d * reach;
    return false;
}

// D29 random waypoints. Each UAV starts at a drawn point (x, y in the box,
// z in [z_min, z_max]: three draws of its D7 stream, in that order) and
// draws its first target the same way. Each step after the first it flies
// toward the target, at most v_i * step horizontally and v_vrt * step
// vertically; on arrival it draws a pause of floor(u * pause_max / step)
// steps, then the next target, and stays at the waypoint while paused.
class WaypointPlacement final : public MovingPlacement {
public:
    WaypointPlacement(const Params& p, std::uint64_t seed) : MovingPlacement(p) {
        const auto U = uav_count(p);
        for (std::size_t i = 0; i < U; ++i) {
            Uav u{uav_stream(seed, i)};
            draw(u, u.x, u.y, u.z);
            draw(u, u.tx, u.ty, u.tz);
            m_uavs.push_back(u);
        }
    }
    std::size_t uavs() const noexcept override { return m_uavs.size(); }

private:
    struct Uav {
        Xoshiro256ss rng;
        double x = 0, y = 0, z = 0, tx = 0, ty = 0, tz = 0;
        std::uint64_t pause = 0;
    };
    void draw(Uav& u, double& x, double& y, double& z) {
        const auto& t = m_params.trajectory;
        const auto& box = t.waypoint_box_m;
        x = box[0] + u.rng.next_double() * (box[1] - box[0]);
        y = box[2] + u.rng.next_double() * (box[3] - box[2]);
        z = t.z_min_m + u.rng.next_double() * (t.z_max_m - t.z_min_m);
    }
    void move(std::uint64_t t, std::span<const double>, std::span<const double>, UavStates& pos) override {
        const double step_s = m_params.scenario.step_s;
        const double vz = m_params.trajectory.vertical_speed_kmh / 3.6 * step_s;
        pos.resize(m_uavs.size());
        for (std::size_t i = 0; i < m_uavs.size(); ++i) {
            auto& u = m_uavs[i];
            if (t > 0) {
                if (u.pause > 0) {
                    --u.pause;
                } else {
                    const bool flat = approach(u.x, u.y, u.tx, u.ty, m_params.uav.speeds_kmh[i] / 3.6 * step_s);
                    const double dz = u.tz - u.z;
                    const bool level = std::abs(dz) <= vz;
                    u.z = level ? u.tz : u.z + std::copysign(vz, dz);
                    if (flat && level) {
                        u.pause = static_cast<std::uint64_t>(
                            std::floor(u.rng.next_double() * m_params.trajectory.pause_max_s / step_s));
                        draw(u, u.tx, u.ty, u.tz);
                    }
                }
            }
            pos.x_m[i] = u.x;
            pos.y_m[i] = u.y;
            pos.z_m[i] = u.z;
        }
    }
    std::vector<Uav> m_uavs;
};

// D29 greedy: from the hover points at height z0, each step after the
// first each UAV in turn (1..U) moves at most v_i * step toward the
// centroid of the vehicles in no UAV's range (D8, the UAVs before it at
// their new positions), else holds.
class GreedyPlacement final : public MovingPlacement {
public:
    explicit GreedyPlacement(const Params& p) : MovingPlacement(p) { hover_points(p, uav_count(p), m_x, m_y); }
    std::size_t uavs() const noexcept override { return m_x.size(); }

private:
    void move(std::uint64_t t, std::span<const double> vx, std::span<const double> vy, UavStates& pos) override {
        const std::size_t U = m_x.size();
        const double range = m_params.uav.range_m;
        pos.resize(U);
        for (std::size_t i = 0; t > 0 && i < U; ++i) {
            double sx = 0.0, sy = 0.0;
            std::size_t n = 0;
            for (std::size_t j = 0; j < vx.size(); ++j) {
                bool covered = false;
                for (std::size_t k = 0; k < U && !covered; ++k) {
                    covered = std::hypot(vx[j] - m_x[k], vy[j] - m_y[k]) <= range;
                }
                if (!covered) {
                    sx += vx[j];
                    sy += vy[j];
                    ++n;
                }
            }
            if (n > 0) {
                approach(m_x[i], m_y[i], sx / static_cast<double>(n), sy / static_cast<double>(n),
                         m_params.uav.speeds_kmh[i] / 3.6 * m_params.scenario.step_s);
            }
        }
        for (std::size_t i = 0; i < U; ++i) {
            pos.x_m[i] = m_x[i];
            pos.y_m[i] = m_y[i];
            pos.z_m[i] = m_params.trajectory.z0_m;
        }
    }
    std::vector<double> m_x, m_y;
};

} // namespace

std::unique_ptr<Placement> make_placement(const Params& p, std::uint64_t seed, std::uint64_t steps) {
    switch (p.trajectory.policy) {
    case Policy::report: return std::make_unique<ReportPlacement>(p, seed, steps);
    case Policy::hover: return std::make_unique<HoverPlacement>(p);
    case Policy::random_waypoint: return std::make_unique<WaypointPlacement>(p, seed);
    case Policy::greedy: return std::make_unique<GreedyPlacement>(p);
    case Policy::file: break;
    }
    throw Error("cannot place UAVs by trajectory.policy \"file\": its positions come with a trajectory file "
                "('davn replay --trajectories FILE')");
}

std::unique_ptr<Placement> replay_positions(Positions positions, const Params& p) {
    return std::make_unique<GivenPlacement>(std::move(positions), p);
}

} // namespace davn::models
