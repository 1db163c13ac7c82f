// SPDX-License-Identifier: MIT
#pragma once

#include "common/random.hpp"
#include "traffic/scenario.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

// Demand that davn makes: how many vehicles of each kind, which vehicle is
// of which kind, and for demand by density where each one starts on its
// loop and the SUMO routes file that says so. Pure functions; the only
// randomness is the seeded shuffle of kinds over the vehicles.
namespace davn::traffic {

enum class VehicleKind { ordinary, aggressive, emergency };

// The vType id of a kind among the scenario's types.
const std::string& vtype_id(const VehicleTypes& types, VehicleKind kind) noexcept;

struct VehicleCounts {
    int total = 0;
    int ordinary = 0;
    int aggressive = 0;
    int emergency = 0;
};

// round(density * length_km): vehicles per km of road times the loop's
// length (D2; the ring's 4.002 km), rounded half away from zero.
int vehicle_count(double density_veh_per_km, double length_km);

// Exact quotas: aggressive = round(aggressive_share * total), emergency =
// round(emergency_share * total) but at most what is left, ordinary = rest.
VehicleCounts vehicle_quotas(int total, double aggressive_share, double emergency_share);

struct Departure {
    std::string id;        // "v0", "v1", ... in slot order
    VehicleKind kind = VehicleKind::ordinary;
    std::size_t edge = 0;  // index into the loop's edges
    double pos_m = 0.0;    // front bumper, metres from the edge's start
    int lane = 0;
};

struct RoutePlan {
    VehicleCounts counts;
    std::vector<Departure> vehicles;
};

// The kinds of counts.total vehicles in vehicle order: the exact quotas
// (aggressive, emergency, ordinary) in a Fisher-Yates shuffle driven by
// SplitMix64(seed).
std::vector<VehicleKind> shuffled_kinds(const VehicleCounts& counts, std::uint64_t seed);

// N = counts.total vehicles on the loop at t = 0: slot k sits at loop
// distance (k + 1/2) C / N from the start of the first edge (C = sum of the
// edge lengths) on lane k mod lanes, so every lane holds every lanes-th slot
// and the slots are evenly spaced along the loop. Slot k's kind is
// shuffled_kinds(counts, seed)[k].
RoutePlan plan_routes(const VehicleCounts& counts, std::uint64_t seed,
                      const std::vector<LoopEdge>& loop, int lanes);

// The SUMO routes file: one route per edge that goes once round the loop
// from that edge and is repeated `repeat` more times, and one vehicle per
// departure, all departing at time 0 with speed 0 (always insertable; the
// start-up transient is what --warmup is for).
std::string routes_xml(const RoutePlan& plan, const std::vector<LoopEdge>& loop, int repeat,
                       const VehicleTypes& types);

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
