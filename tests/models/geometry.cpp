// SPDX-License-Identifier: MIT
// D31 (models/geometry.hpp): road sample points, the cells vehicles visit,
// and the k-means of the hover points.
#include "models/geometry.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

using namespace davn::models;
using davn::Area;
using davn::Road;
using davn::RoadLane;
using Catch::WithinAbs;

namespace {

RoadLane lane(std::string edge, int index, std::vector<double> x, std::vector<double> y) {
    RoadLane l;
    l.id = edge + "_" + std::to_string(index);
    l.edge = std::move(edge);
    l.index = index;
    l.x_m = std::move(x);
    l.y_m = std::move(y);
    return l;
}

void check_points(const Points& p, const std::vector<double>& x, const std::vector<double>& y) {
    REQUIRE(p.size() == x.size());
    REQUIRE(p.y_m.size() == y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        INFO("point " << i);
        CHECK_THAT(p.x_m[i], WithinAbs(x[i], 1e-12));
        CHECK_THAT(p.y_m[i], WithinAbs(y[i], 1e-12));
    }
}

// An independent k-means, written for the test from the header's words
// (not from geometry.cpp): the full n x k matrix of squared distances, a
// cumulative array searched from the start for k-means++, and the means
// taken cluster by cluster.
Clusters naive_kmeans(const Points& p, std::size_t k, Xoshiro256ss& rng, int max_iterations) {
    const std::size_t n = p.size();
    auto d2 = [&](std::size_t j, double cx, double cy) {
        return (p.x_m[j] - cx) * (p.x_m[j] - cx) + (p.y_m[j] - cy) * (p.y_m[j] - cy);
    };
    Clusters r;
    std::vector<std::size_t> chosen;
    double u = rng.next_double();
    chosen.push_back(std::min<std::size_t>(n - 1, static_cast<std::size_t>(std::floor(u * static_cast<double>(n)))));
    while (chosen.size() < k) {
        std::vector<double> weight(n);
        for (std::size_t j = 0; j < n; ++j) {
            double best = std::numeric_limits<double>::infinity();
            for (const auto c : chosen) best = std::min(best, d2(j, p.x_m[c], p.y_m[c]));
            weight[j] = best;
        }
        std::vector<double> cum(n);
        double run = 0.0;
        for (std::size_t j = 0; j < n; ++j) cum[j] = run += weight[j];
        u = rng.next_double();
        std::size_t pick = n;
        if (run > 0.0) {
            for (std::size_t j = 0; j < n; ++j) {
                if (cum[j] > u * run) {
                    pick = j;
                    break;
                }
            }
            if (pick == n) {
                for (std::size_t j = 0; j < n; ++j)
                    if (weight[j] > 0.0) pick = j;
            }
        } else {
            pick = std::min<std::size_t>(n - 1, static_cast<std::size_t>(std::floor(u * static_cast<double>(n))));
        }
        chosen.push_back(pick);
    }
    for (const auto c : chosen) r.centres.push_back(p.x_m[c], p.y_m[c]);
    auto assign = [&] {
        std::vector<std::size_t> a(n);
        for (std::size_t j = 0; j < n; ++j) {
            std::vector<double> row(k);
            for (std::size_t i = 0; i < k; ++i) row[i] = d2(j, r.centres.x_m[i], r.centres.y_m[i]);
            std::size_t best = 0;
            for (std::size_t i = 0; i < k; ++i)
                if (row[i] < row[best]) best = i;
            a[j] = best;
        }
        return a;
    };
    r.cluster = assign();
    for (int it = 1; it <= max_iterations; ++it) {
        r.iterations = it;
        for (std::size_t i = 0; i < k; ++i) {
            double sx = 0.0, sy = 0.0;
            std::size_t m = 0;
            for (std::size_t j = 0; j < n; ++j) {
                if (r.cluster[j] != i) continue;
                sx += p.x_m[j];
                sy += p.y_m[j];
                ++m;
            }
            if (m > 0) {
                r.centres.x_m[i] = sx / static_cast<double>(m);
                r.centres.y_m[i] = sy / static_cast<double>(m);
            }
        }
        const auto next = assign();
        const bool same = next == r.cluster;
        r.cluster = next;
        if (same) break;
    }
    return r;
}

// Blobs of points around `centres`, from a stream of their own.
Points blobs(const std::vector<std::pair<double, double>>& centres, std::size_t per, double spread,
             std::uint64_t seed) {
    Xoshiro256ss rng(seed);
    Points p;
    for (std::size_t b = 0; b < per; ++b)
        for (const auto& [cx, cy] : centres)
            p.push_back(cx + spread * (rng.next_double() - 0.5), cy + spread * (rng.next_double() - 0.5));
    return p;
}

} // namespace

TEST_CASE("road samples: every 10 m along a lane, and its ends (D31)", "[models][geometry]") {
    SECTION("a straight 100 m lane gives 0, 10, ..., 100") {
        Road road;
        road.lanes.push_back(lane("e", 0, {0, 100}, {0, 0}));
        std::vector<double> x, y;
        for (int k = 0; k <= 10; ++k) {
            x.push_back(10.0 * k);  // hand calculation: s = 10 k, the end at 100
            y.push_back(0.0);
        }
        check_points(road_sample_points(road), x, y);
    }
    SECTION("a 95 m lane ends with a 5 m gap") {
        Road road;
        road.lanes.push_back(lane("e", 0, {0, 0}, {0, 95}));
        check_points(road_sample_points(road), std::vector<double>(11, 0.0),
                     {0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 95});
    }
    SECTION("a point within 1 mm of the end gives way to it") {
        Road road;
        road.lanes.push_back(lane("e", 0, {0, 20.0005}, {0, 0}));
        check_points(road_sample_points(road), {0, 10, 20.0005}, {0, 0, 0});
        road.lanes[0].x_m[1] = 20.002;  // 2 mm: both
        check_points(road_sample_points(road), {0, 10, 20, 20.002}, {0, 0, 0, 0});
    }
    SECTION("along a bent shape by its arc length, over a repeated point") {
        // (0,0) -> (15,0) -> (15,0) -> (15,15): 30 m; s = 10 at (10,0), s = 20 at (15,5).
        Road road;
        road.lanes.push_back(lane("e", 0, {0, 15, 15, 15}, {0, 0, 0, 15}));
        check_points(road_sample_points(road), {0, 10, 15, 15}, {0, 0, 5, 15});
    }
    SECTION("one lane per edge, the first, edges by id; ends shared are kept") {
        Road road;
        road.lanes.push_back(lane("b", 0, {10, 20}, {0, 0}));
        road.lanes.push_back(lane("a", 1, {0, 0}, {5, 10}));
        road.lanes.push_back(lane("a", 0, {0, 10}, {0, 0}));
        check_points(road_sample_points(road), {0, 10, 10, 20}, {0, 0, 0, 0});
    }
    SECTION("a lane's own length is not its drawn one") {
        Road road;
        road.lanes.push_back(lane("e", 0, {0, 20}, {0, 0}));
        road.lanes[0].length_m = 55.0;
        check_points(road_sample_points(road), {0, 10, 20}, {0, 0, 0});
    }
    SECTION("no lanes, no points") { CHECK(road_sample_points(Road{}).size() == 0); }
}

TEST_CASE("visited cells: each 10 m cell a vehicle was in, once, by row then column", "[models][geometry]") {
    VisitedCells cells(Area{100.0, 200.0, 300.0, 400.0});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> x{101, 109, 115, 101, nan, 101};
    const std::vector<double> y{201, 209, 201, 225, 201, 201};
    cells.add(x, y);
    cells.add(std::vector<double>{115}, std::vector<double>{205});  // another step, a cell seen before
    CHECK(cells.size() == 3);
    // Cells (row 0, col 0), (0, 1), (2, 0): their centres.
    check_points(cells.points(), {105, 115, 105}, {205, 205, 225});
}

TEST_CASE("k-means: separated clusters give their centroids", "[models][geometry][kmeans]") {
    Points p;
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {2, 0}, {0, 2}, {2, 2}}) {
        p.push_back(x, y);
        p.push_back(x + 1000, y + 1000);
    }
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        INFO("seed " << seed);
        Xoshiro256ss rng(seed);
        const auto r = kmeans(p, 2, rng);
        REQUIRE(r.centres.size() == 2);
        // Whichever is first: (1, 1) and (1001, 1001), the means of the four.
        const std::size_t low = r.centres.x_m[0] < r.centres.x_m[1] ? 0 : 1;
        CHECK_THAT(r.centres.x_m[low], WithinAbs(1.0, 1e-12));
        CHECK_THAT(r.centres.y_m[low], WithinAbs(1.0, 1e-12));
        CHECK_THAT(r.centres.x_m[1 - low], WithinAbs(1001.0, 1e-12));
        CHECK_THAT(r.centres.y_m[1 - low], WithinAbs(1001.0, 1e-12));
        for (std::size_t j = 0; j < p.size(); ++j) CHECK(r.cluster[j] == (j % 2 == 0 ? low : 1 - low));
    }
}

TEST_CASE("k-means: a point as near two centres goes to the lower index", "[models][geometry][kmeans]") {
    // A = (-2, 0), B = (2, 0), M = (0, 0). With the seeding picking A then B
    // (u0 < 1/3 picks point 0; from A, D^2 = 0, 16, 4, so u1 < 16 / 20 picks
    // B), M is 2 m from both: it joins centre 0, which moves to (-1, 0);
    // then M is 1 m from centre 0 and 2 m from centre 1: nothing changes.
    Points p;
    p.push_back(-2, 0);
    p.push_back(2, 0);
    p.push_back(0, 0);
    std::uint64_t seed = 1;
    for (;; ++seed) {
        Xoshiro256ss r(seed);
        const double u0 = r.next_double(), u1 = r.next_double();
        if (u0 < 1.0 / 3.0 && u1 < 0.8) break;
    }
    INFO("seed " << seed);
    Xoshiro256ss rng(seed);
    const auto r = kmeans(p, 2, rng);
    CHECK(r.cluster == std::vector<std::size_t>{0, 1, 0});
    CHECK_THAT(r.centres.x_m[0], WithinAbs(-1.0, 1e-15));
    CHECK_THAT(r.centres.x_m[1], WithinAbs(2.0, 1e-15));
    CHECK(r.iterations == 1);
}

TEST_CASE("k-means: k draws, fewer distinct points than k, one cluster", "[models][geometry][kmeans]") {
    Points same;
    for (int j = 0; j < 3; ++j) same.push_back(5, 5);
    Xoshiro256ss rng(3), copy(3);
    const auto r = kmeans(same, 4, rng);
    for (int d = 0; d < 4; ++d) copy.next();
    CHECK(rng.next() == copy.next());  // exactly k = 4 draws
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK_THAT(r.centres.x_m[i], WithinAbs(5.0, 0));
        CHECK_THAT(r.centres.y_m[i], WithinAbs(5.0, 0));
    }
    CHECK(r.cluster == std::vector<std::size_t>{0, 0, 0});

    // k = 1: the mean of all.
    Points p;
    p.push_back(0, 0);
    p.push_back(3, 0);
    p.push_back(0, 9);
    Xoshiro256ss one(1);
    const auto m = kmeans(p, 1, one);
    CHECK_THAT(m.centres.x_m[0], WithinAbs(1.0, 1e-15));
    CHECK_THAT(m.centres.y_m[0], WithinAbs(3.0, 1e-15));
}

TEST_CASE("k-means agrees with an independent naive implementation", "[models][geometry][kmeans]") {
    const auto points = blobs({{0, 0}, {900, 50}, {400, 700}, {-300, 500}, {1200, 1200}}, 60, 400.0, 99);
    for (const std::size_t k : {1, 2, 3, 5, 8, 17}) {
        for (std::uint64_t seed : {1, 2, 7, 1234567}) {
            INFO("k " << k << " seed " << seed);
            Xoshiro256ss a(seed), b(seed);
            const auto got = kmeans(points, k, a);
            const auto want = naive_kmeans(points, k, b, 100);
            CHECK(got.iterations == want.iterations);
            CHECK(got.cluster == want.cluster);
            for (std::size_t i = 0; i < k; ++i) {
                CHECK_THAT(got.centres.x_m[i], WithinAbs(want.centres.x_m[i], 1e-9));
                CHECK_THAT(got.centres.y_m[i], WithinAbs(want.centres.y_m[i], 1e-9));
            }
        }
    }
    // Few iterations: stopped before convergence, the same again.
    Xoshiro256ss a(5), b(5);
    const auto got = kmeans(points, 8, a, 1);
    const auto want = naive_kmeans(points, 8, b, 1);
    CHECK(got.iterations == 1);
    CHECK(got.cluster == want.cluster);
}

TEST_CASE("hover points: k-means on the geometry stream of the dataset seed", "[models][geometry]") {
    const auto points = blobs({{0, 0}, {1000, 0}}, 50, 100.0, 4);
    const auto h = road_hover_points(points, 3, 42);
    auto stream = uav_stream(42, 64);  // D7's derivation, index max_uavs
    const auto c = kmeans(points, 3, stream, 100).centres;
    REQUIRE(h.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK_THAT(h.x_m[i], WithinAbs(c.x_m[i], 0));
        CHECK_THAT(h.y_m[i], WithinAbs(c.y_m[i], 0));
    }
}
