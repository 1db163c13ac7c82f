// SPDX-License-Identifier: MIT
#include "models/geometry.hpp"

#include "common/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace davn::models {

namespace {

// The samples of one lane's shape (road_sample_points).
void sample_lane(const RoadLane& lane, double spacing, Points& out) {
    const auto& x = lane.x_m;
    const auto& y = lane.y_m;
    const std::size_t m = std::min(x.size(), y.size());
    if (m == 0) return;
    out.push_back(x[0], y[0]);
    if (m == 1) return;
    // Arc length at each shape point.
    std::vector<double> at(m, 0.0);
    for (std::size_t j = 1; j < m; ++j) {
        const double dx = x[j] - x[j - 1], dy = y[j] - y[j - 1];
        at[j] = at[j - 1] + std::sqrt(dx * dx + dy * dy);
    }
    const double length = at[m - 1];
    std::size_t seg = 0;  // the segment [at[seg], at[seg + 1]] holding s
    for (std::uint64_t k = 1;; ++k) {
        const double s = static_cast<double>(k) * spacing;
        if (!(s < length - road_sample_end_merge_m)) break;
        while (seg + 2 < m && !(s < at[seg + 1])) ++seg;
        const double len = at[seg + 1] - at[seg];  // > 0: s lies inside it
        const double t = (s - at[seg]) / len;
        out.push_back(x[seg] + t * (x[seg + 1] - x[seg]), y[seg] + t * (y[seg + 1] - y[seg]));
    }
    out.push_back(x[m - 1], y[m - 1]);
}

double squared_distance(double ax, double ay, double bx, double by) {
    const double dx = ax - bx, dy = ay - by;
    return dx * dx + dy * dy;
}

// The nearest centre of point j (a tie to the lower index).
std::size_t nearest(const Points& p, std::size_t j, const Points& c) {
    std::size_t best = 0;
    double best_d = squared_distance(p.x_m[j], p.y_m[j], c.x_m[0], c.y_m[0]);
    for (std::size_t i = 1; i < c.size(); ++i) {
        const double d = squared_distance(p.x_m[j], p.y_m[j], c.x_m[i], c.y_m[i]);
        if (d < best_d) {
            best_d = d;
            best = i;
        }
    }
    return best;
}

std::size_t uniform_index(double u, std::size_t n) {
    return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
}

} // namespace

Points road_sample_points(const Road& road, double spacing_m) {
    if (!(spacing_m > 0.0) || !std::isfinite(spacing_m)) {
        throw Error(fmt::format("cannot sample a road every {} m: the spacing must be a finite number > 0", spacing_m));
    }
    // Each edge's first lane, by edge id; stable, so a tie keeps the road's order.
    std::vector<const RoadLane*> lanes;
    for (const auto& lane : road.lanes) lanes.push_back(&lane);
    std::stable_sort(lanes.begin(), lanes.end(), [](const RoadLane* a, const RoadLane* b) {
        return a->edge != b->edge ? a->edge < b->edge : a->index < b->index;
    });
    Points out;
    const std::string* edge = nullptr;
    for (const auto* lane : lanes) {
        if (edge != nullptr && *edge == lane->edge) continue;
        edge = &lane->edge;
        sample_lane(*lane, spacing_m, out);
    }
    return out;
}

VisitedCells::VisitedCells(const Area& area, double cell_m) : m_area(area), m_cell_m(cell_m) {
    if (!(cell_m > 0.0) || !std::isfinite(cell_m)) {
        throw Error(fmt::format("cannot grid an area in cells of {} m: the size must be a finite number > 0", cell_m));
    }
}

void VisitedCells::add(std::span<const double> x_m, std::span<const double> y_m) {
    const std::size_t n = std::min(x_m.size(), y_m.size());
    for (std::size_t j = 0; j < n; ++j) {
        if (!std::isfinite(x_m[j]) || !std::isfinite(y_m[j])) continue;
        const auto col = static_cast<std::int64_t>(std::floor((x_m[j] - m_area.x_min_m) / m_cell_m));
        const auto row = static_cast<std::int64_t>(std::floor((y_m[j] - m_area.y_min_m) / m_cell_m));
        m_cells.emplace(row, col);
    }
}

Points VisitedCells::points() const {
    Points out;
    for (const auto& [row, col] : m_cells) {
        out.push_back(m_area.x_min_m + (static_cast<double>(col) + 0.5) * m_cell_m,
                      m_area.y_min_m + (static_cast<double>(row) + 0.5) * m_cell_m);
    }
    return out;
}

Clusters kmeans(const Points& points, std::size_t k, Xoshiro256ss& rng, int max_iterations) {
    const std::size_t n = points.size();
    if (n == 0 || k == 0 || points.y_m.size() != n) {
        throw Error(fmt::format("cannot cluster {} points into {} clusters", n, k));
    }
    Clusters r;
    auto& c = r.centres;
    // k-means++: one draw per centre.
    const auto first = uniform_index(rng.next_double(), n);
    c.push_back(points.x_m[first], points.y_m[first]);
    std::vector<double> d2(n);
    for (std::size_t j = 0; j < n; ++j) d2[j] = squared_distance(points.x_m[j], points.y_m[j], c.x_m[0], c.y_m[0]);
    while (c.size() < k) {
        const double u = rng.next_double();
        double total = 0.0;
        for (std::size_t j = 0; j < n; ++j) total += d2[j];
        std::size_t pick = n;
        if (total > 0.0) {
            const double target = u * total;
            double sum = 0.0;
            for (std::size_t j = 0; j < n && pick == n; ++j) {
                sum += d2[j];
                if (sum > target) pick = j;
            }
            for (std::size_t j = n; pick == n && j-- > 0;) {
                if (d2[j] > 0.0) pick = j;
            }
        } else {
            pick = uniform_index(u, n);
        }
        c.push_back(points.x_m[pick], points.y_m[pick]);
        const std::size_t i = c.size() - 1;
        for (std::size_t j = 0; j < n; ++j)
            d2[j] = std::min(d2[j], squared_distance(points.x_m[j], points.y_m[j], c.x_m[i], c.y_m[i]));
    }
    // Lloyd.
    r.cluster.resize(n);
    for (std::size_t j = 0; j < n; ++j) r.cluster[j] = nearest(points, j, c);
    std::vector<double> sx(k), sy(k);
    std::vector<std::size_t> count(k);
    while (r.iterations < max_iterations) {
        ++r.iterations;
        std::fill(sx.begin(), sx.end(), 0.0);
        std::fill(sy.begin(), sy.end(), 0.0);
        std::fill(count.begin(), count.end(), 0);
        for (std::size_t j = 0; j < n; ++j) {
            sx[r.cluster[j]] += points.x_m[j];
            sy[r.cluster[j]] += points.y_m[j];
            ++count[r.cluster[j]];
        }
        for (std::size_t i = 0; i < k; ++i) {
            if (count[i] > 0) {
                c.x_m[i] = sx[i] / static_cast<double>(count[i]);
                c.y_m[i] = sy[i] / static_cast<double>(count[i]);
            }
        }
        bool changed = false;
        for (std::size_t j = 0; j < n; ++j) {
            const auto i = nearest(points, j, c);
            changed = changed || i != r.cluster[j];
            r.cluster[j] = i;
        }
        if (!changed) break;
    }
    return r;
}

Points road_hover_points(const Points& samples, std::size_t uavs, std::uint64_t seed) {
    auto rng = uav_stream(seed, geometry_stream);
    return kmeans(samples, uavs, rng).centres;
}

} // namespace davn::models
