// SPDX-License-Identifier: MIT
#pragma once

#include "common/random.hpp"
#include "traffic/scenario.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

// Route generation for the ring scenario: how many vehicles of each kind,
// where each one starts, and the SUMO routes file that says so. Pure
// functions; the only randomness is the seeded shuffle of kinds over the
// start slots.
namespace davn::traffic {

enum class VehicleKind { ordinary, aggressive, emergency };

// The vType id in data/scenarios/ring/vtypes.add.xml.
std::string_view vtype_id(VehicleKind kind) noexcept;

struct VehicleCounts {
    int total = 0;
    int ordinary = 0;
    int aggressive = 0;
    int emergency = 0;
};

// round(density * ring_length_km): vehicles per km of road times the ring's
// length (D2), rounded half away from zero.
int vehicle_count(double density_veh_per_km);

// Exact quotas: aggressive = round(aggressive_share * total), emergency =
// round(emergency_share * total) but at most what is left, ordinary = rest.
VehicleCounts vehicle_quotas(int total, double aggressive_share, double emergency_share);

struct Departure {
    std::string id;        // "v0", "v1", ... in slot order
    VehicleKind kind = VehicleKind::ordinary;
    std::size_t edge = 0;  // index into the ring's edges
    double pos_m = 0.0;    // front bumper, metres from the edge's start
    int lane = 0;
};

struct RoutePlan {
    VehicleCounts counts;
    std::vector<Departure> vehicles;
};

// N = counts.total vehicles on the ring at t = 0: slot k sits at ring
// distance (k + 1/2) C / N from the start of the first edge (C = sum of the
// edge lengths) on lane k mod lanes, so every lane holds every lanes-th slot
// and the slots are evenly spaced along the ring. The kinds (the exact
// quotas) are assigned to the slots by a Fisher-Yates shuffle driven by
// SplitMix64(seed).
RoutePlan plan_routes(const VehicleCounts& counts, std::uint64_t seed,
                      const std::vector<RingEdge>& ring, int lanes);

// The SUMO routes file: one route per edge that goes once round the ring
// from that edge and is repeated `repeat` more times, and one vehicle per
// departure, all departing at time 0 with speed 0 (always insertable; the
// start-up transient is what --warmup is for).
std::string routes_xml(const RoutePlan& plan, const std::vector<RingEdge>& ring, int repeat);

namespace detail {

// floor(u * n) for u = unit_interval(rng.next()) (common/random.hpp): an
// index in [0, n). The bias is at most n / 2^53, irrelevant for the few
// thousand slots here.
std::size_t uniform_index(SplitMix64& rng, std::size_t n) noexcept;

// Fisher-Yates from the back: for i = n-1 .. 1, swap v[i] with v[j],
// j = uniform_index(rng, i + 1).
template <typename T>
void shuffle(std::vector<T>& v, SplitMix64& rng) {
    for (std::size_t i = v.size(); i > 1; --i) {
        const std::size_t j = uniform_index(rng, i);
        std::swap(v[i - 1], v[j]);
    }
}

} // namespace detail

} // namespace davn::traffic
