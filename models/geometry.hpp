// SPDX-License-Identifier: MIT
#pragma once

// Placements from a scenario's road (D31): the road's sample points, the
// cells the vehicles visited when there is no road to sample, and the
// k-means that puts the hover points on them. Pure functions: the same
// inputs give the same bits on every machine (plain double arithmetic in a
// fixed order, sqrt only, no unordered containers, no threads).

#include "common/road.hpp"
#include "models/params.hpp"
#include "models/rng.hpp"

#include <cstddef>
#include <cstdint>
#include <set>
#include <span>
#include <utility>
#include <vector>

namespace davn::models {

// Points in the plane, in the network's frame.
struct Points {
    std::vector<double> x_m, y_m;

    std::size_t size() const noexcept { return x_m.size(); }
    void push_back(double x, double y) {
        x_m.push_back(x);
        y_m.push_back(y);
    }
};

inline constexpr double road_sample_spacing_m = 10.0;
// A point closer than this to its lane's end gives way to the end itself.
inline constexpr double road_sample_end_merge_m = 1e-3;

// D31 road sample points. One lane per edge: the edge's first lane (index
// 0; the lowest index an edge has, the first of them in the road's order on
// a tie), edges in the order of their ids (bytewise). Along each such lane's
// shape, by the shape's own arc length s (segment lengths
// sqrt(dx^2 + dy^2); RoadLane::length_m is not used, since SUMO may give a
// lane a length other than its drawn one), with L the shape's length:
//   - its start point (s = 0), exactly the shape's first point;
//   - the points at s = k * spacing, k = 1, 2, ..., while
//     k * spacing < L - road_sample_end_merge_m, each interpolated
//     linearly on its segment;
//   - its end point (s = L), exactly the shape's last point.
// So a straight 100 m lane gives 0, 10, ..., 90, 100 (11 points) and a 95 m
// one 0, 10, ..., 90, 95: the last gap is in (1 mm, spacing + 1 mm]. Ends
// shared by consecutive edges are kept twice. A shape of one point gives
// that point; an empty one nothing.
Points road_sample_points(const Road& road, double spacing_m = road_sample_spacing_m);

// The sample points of a road without lanes (its area from the vehicles):
// the cells of a grid of `cell_m` squares anchored at the area's lower-left
// corner (x_min, y_min) that at least one recorded vehicle position falls
// in, at any step; a cell counts once however often it is visited, so the
// points weigh the road by its extent, as the lanes' samples do, not by its
// traffic. Points are the cells' centres, in (row, column) order.
class VisitedCells {
public:
    explicit VisitedCells(const Area& area, double cell_m = road_sample_spacing_m);
    // Non-finite positions are skipped.
    void add(std::span<const double> x_m, std::span<const double> y_m);
    Points points() const;
    std::size_t size() const noexcept { return m_cells.size(); }

private:
    Area m_area;
    double m_cell_m;
    std::set<std::pair<std::int64_t, std::int64_t>> m_cells;  // (row, column)
};

struct Clusters {
    Points centres;                    // k
    std::vector<std::size_t> cluster;  // per point, the index of its centre
    int iterations = 0;                // Lloyd iterations run (0 to max_iterations)
};

// k-means of `points` (n >= 1, k >= 1), from k-means++ seeding that draws
// exactly k numbers of `rng` (next_double, in [0, 1)), one per centre:
//   - centre 0 is point floor(u n) (n - 1 at most);
//   - centre c (c = 1 .. k-1) is the point picked by u with weight D^2, the
//     squared distance to its nearest centre so far: the first point, in
//     point order, whose running sum of D^2 exceeds u S, S the sum over all
//     points (the last point of D^2 > 0 when rounding leaves none); when
//     S = 0 (every point lies on a centre: fewer distinct points than k) it
//     is point floor(u n) instead.
// Then each point goes to its nearest centre (squared distance; a tie to
// the lower centre index), and Lloyd iterations follow: each moves every
// centre to the mean of its points (summed in point order; a centre with
// no point stays), then assigns the points again; they stop when no point
// changes cluster, or after max_iterations.
Clusters kmeans(const Points& points, std::size_t k, Xoshiro256ss& rng, int max_iterations = 100);

// The stream the D31 k-means draws from: the D7 derivation with index
// max_uavs (uav_stream(seed, geometry_stream), as if a UAV 65), which no UAV
// has, so the hover points leave every UAV's own stream untouched.
inline constexpr std::size_t geometry_stream = max_uavs;

// D31 hover points: the k = `uavs` centres of kmeans(points, uavs,
// uav_stream(seed, geometry_stream)), 100 iterations at most, in centre
// order (UAV i hovers over centre i).
Points road_hover_points(const Points& samples, std::size_t uavs, std::uint64_t seed);

} // namespace davn::models
