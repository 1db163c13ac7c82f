// SPDX-License-Identifier: MIT
#include "traffic/demand.hpp"

#include "common/files.hpp"
#include "common/process.hpp"
#include "common/text.hpp"
#include "traffic/routes.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

namespace davn::traffic {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> in_scenario(const std::vector<std::string>& files) {
    std::vector<std::string> out;
    for (const auto& f : files) out.push_back("scenario/" + f);
    return out;
}

// The vehicle types: the scenario's additional files, or davn's own types.
std::vector<std::string> additional_files(const Scenario& s, const fs::path& dir) {
    if (!uses_default_vtypes(s)) return in_scenario(s.additional_files);
    fs::copy_file(default_vtypes_file(), dir / default_vtypes_file_name);
    return {default_vtypes_file_name};
}

std::optional<std::string> by_density(const Scenario& s, const Parameters& p, const Road& road, const fs::path& dir,
                                      Demanded& out) {
    const auto loop = loop_on_road(s, road);
    double length_m = 0.0;
    for (const auto& e : loop) length_m += e.length_m;
    const double length_km = s.loop_length_km ? *s.loop_length_km : length_m / 1000.0;
    const auto counts =
        vehicle_quotas(vehicle_count(p.density_veh_per_km, length_km), p.aggressive_share, p.emergency_share);
    out.counts = counts;
    if (counts.total < 1) {
        return fmt::format("density {} veh/km gives no vehicle on the {} km loop of scenario '{}'",
                           value_text(p.density_veh_per_km), value_text(length_km), s.name);
    }
    const double end_s = static_cast<double>(p.warmup_ms + p.duration_ms) / 1000.0;
    const int repeat = static_cast<int>(std::ceil(end_s * max_vehicle_speed_mps / length_m)) + 1;
    const auto plan = plan_routes(counts, p.seed, loop, loop.front().lanes);
    write_file(dir / "routes.rou.xml", routes_xml(plan, loop, repeat, s.vehicle_types));
    out.route_files = {"routes.rou.xml"};
    out.constant_vehicles = true;
    return std::nullopt;
}

std::optional<std::string> by_rate(const Scenario& s, const Parameters& p, const fs::path& dir,
                                   const Environment& env, RunReader& reader, Demanded& out) {
    Command trips;
    trips.program = require_python();
    // Trips of passenger cars between random edges, entering at the rate
    // over the whole run; --validate keeps only those that have a route.
    trips.args = {require_random_trips().string(),
                  "--net-file", network_file_name,
                  "--output-trip-file", "trips.trips.xml",
                  "--seed", value_text(p.seed),
                  "--begin", "0",
                  "--end", seconds_text(p.warmup_ms + p.duration_ms),
                  "--insertion-rate", value_text(p.rate_veh_per_h),
                  "--vclass", "passenger",
                  "--validate"};
    trips.cwd = dir;
    trips.env = env;
    const auto made = capture(trips);
    write_file(dir / "randomTrips.log", made.output);
    if (!made.status.ok()) {
        out.failed_log = "randomTrips.log";
        return fmt::format("randomTrips.py exited with status {}", made.status.shell_code());
    }
    VehicleCounts counts;
    reader.set_types(dir / "trips.trips.xml", dir / "routes.rou.xml", [&](std::size_t n) {
        counts = vehicle_quotas(static_cast<int>(n), p.aggressive_share, p.emergency_share);
        std::vector<std::string> types;
        for (const auto kind : shuffled_kinds(counts, p.seed)) types.push_back(vtype_id(s.vehicle_types, kind));
        return types;
    });
    out.counts = counts;
    if (counts.total < 1) {
        return fmt::format("randomTrips.py made no trip with a route on the network of scenario '{}' at {} veh/h",
                           s.name, value_text(p.rate_veh_per_h));
    }
    out.route_files = {"routes.rou.xml"};
    return std::nullopt;
}

// The scenario's own routes, each edge of them on the network: SUMO names
// no file for a route over a missing edge.
std::optional<std::string> by_routes(const Scenario& s, const Road& road, const fs::path& dir, RunReader& reader,
                                     Demanded& out) {
    std::set<std::string> edges;
    for (const auto& l : road.lanes) edges.insert(l.edge);
    out.route_files = in_scenario(s.route_files);
    for (const auto& f : out.route_files)
        if (auto unknown = reader.unknown_route_edge(dir / f, edges)) return unknown;
    return std::nullopt;
}

} // namespace

std::optional<std::string> make_demand(const Scenario& s, const Parameters& p, const Road& road, const fs::path& dir,
                                       const Environment& env, RunReader& reader, Demanded& out) {
    out.additional_files = additional_files(s, dir);
    switch (s.demand) {
    case Demand::density: return by_density(s, p, road, dir, out);
    case Demand::rate: return by_rate(s, p, dir, env, reader, out);
    case Demand::scale: return by_routes(s, road, dir, reader, out);
    }
    return std::nullopt;
}

} // namespace davn::traffic
