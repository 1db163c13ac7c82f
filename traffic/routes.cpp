// SPDX-License-Identifier: MIT
#include "traffic/routes.hpp"

#include "common/error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace davn::traffic {

const std::string& vtype_id(const VehicleTypes& types, VehicleKind kind) noexcept {
    switch (kind) {
    case VehicleKind::ordinary: return types.ordinary;
    case VehicleKind::aggressive: return types.aggressive;
    case VehicleKind::emergency: return types.emergency;
    }
    return types.ordinary;
}

int vehicle_count(double density_veh_per_km, double length_km) {
    return static_cast<int>(std::llround(density_veh_per_km * length_km));
}

VehicleCounts vehicle_quotas(int total, double aggressive_share, double emergency_share) {
    VehicleCounts c;
    c.total = total;
    // round(share * N) of the decimal share: 0.35 * 90 is 31.4999... in binary,
    // so nudge by far less than any share's decimal step before rounding.
    auto quota = [total](double share) {
        return static_cast<int>(std::llround(share * total * (1.0 + 1e-12)));
    };
    c.aggressive = quota(aggressive_share);
    c.emergency = quota(emergency_share);
    // Two shares that sum to at most 1 can still both round up past the total.
    if (c.aggressive > total) {
        c.aggressive = total;
    }
    if (c.emergency > total - c.aggressive) {
        c.emergency = total - c.aggressive;
    }
    c.ordinary = total - c.aggressive - c.emergency;
    return c;
}

std::vector<VehicleKind> shuffled_kinds(const VehicleCounts& counts, std::uint64_t seed) {
    std::vector<VehicleKind> kinds;
    kinds.reserve(static_cast<std::size_t>(counts.total));
    kinds.insert(kinds.end(), static_cast<std::size_t>(counts.aggressive), VehicleKind::aggressive);
    kinds.insert(kinds.end(), static_cast<std::size_t>(counts.emergency), VehicleKind::emergency);
    kinds.insert(kinds.end(), static_cast<std::size_t>(counts.ordinary), VehicleKind::ordinary);
    SplitMix64 rng(seed);
    detail::shuffle(kinds, rng);
    return kinds;
}

RoutePlan plan_routes(const VehicleCounts& counts, std::uint64_t seed,
                      const std::vector<LoopEdge>& loop, int lanes) {
    if (loop.empty() || lanes < 1) {
        throw Error("cannot plan routes: the loop has no edges or lanes");
    }
    double circumference = 0.0;
    for (const auto& e : loop) {
        circumference += e.length_m;
    }
    const auto kinds = shuffled_kinds(counts, seed);

    RoutePlan plan;
    plan.counts = counts;
    plan.vehicles.reserve(kinds.size());
    // Vehicle k drives on lane k mod L as the (k div L)-th of that lane's
    // n_l vehicles, which are spaced C / n_l apart (the gap across the start
    // of the loop included); lane l is shifted by (l + 1/2) / L of its
    // spacing. When L divides N this is slot k at (k + 1/2) C / N.
    const auto L = static_cast<std::size_t>(lanes);
    const auto N = kinds.size();
    for (std::size_t k = 0; k < N; ++k) {
        const std::size_t lane = k % L;
        const std::size_t on_lane = N / L + (lane < N % L ? 1 : 0);
        const double lane_spacing = circumference / static_cast<double>(on_lane);
        double s = (static_cast<double>(k / L) + (static_cast<double>(lane) + 0.5) / static_cast<double>(L)) *
                   lane_spacing;
        std::size_t edge = 0;
        while (edge + 1 < loop.size() && s >= loop[edge].length_m) {
            s -= loop[edge].length_m;
            ++edge;
        }
        Departure d;
        d.id = fmt::format("v{}", k);
        d.kind = kinds[k];
        d.edge = edge;
        d.pos_m = s;
        d.lane = static_cast<int>(lane);
        plan.vehicles.push_back(std::move(d));
    }
    return plan;
}

std::string routes_xml(const RoutePlan& plan, const std::vector<LoopEdge>& loop, int repeat,
                       const VehicleTypes& types) {
    std::string out;
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<!-- Written by davn traffic. Every vehicle departs at time 0 and circulates for\n"
           "     the whole run: its route goes once round the loop from its start edge and\n"
           "     is repeated. departSpeed 0 can always be inserted at these spacings. -->\n";
    out += "<routes>\n";
    for (std::size_t i = 0; i < loop.size(); ++i) {
        std::string edges;
        for (std::size_t j = 0; j < loop.size(); ++j) {
            if (j > 0) {
                edges += ' ';
            }
            edges += loop[(i + j) % loop.size()].id;
        }
        out += fmt::format("    <route id=\"loop_{}\" edges=\"{}\" repeat=\"{}\"/>\n", loop[i].id,
                           edges, repeat);
    }
    for (const auto& v : plan.vehicles) {
        out += fmt::format("    <vehicle id=\"{}\" type=\"{}\" route=\"loop_{}\" depart=\"0.00\" "
                           "departLane=\"{}\" departPos=\"{:.2f}\" departSpeed=\"0\"/>\n",
                           v.id, vtype_id(types, v.kind), loop[v.edge].id, v.lane, v.pos_m);
    }
    out += "</routes>\n";
    return out;
}

namespace detail {

std::size_t uniform_index(SplitMix64& rng, std::size_t n) noexcept {
    const auto j = static_cast<std::size_t>(unit_interval(rng.next()) * static_cast<double>(n));
    return j < n ? j : n - 1;
}

} // namespace detail

} // namespace davn::traffic
