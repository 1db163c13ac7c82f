// SPDX-License-Identifier: MIT
#pragma once

// SUMO route files that davn checks or rewrites: a scenario's routes
// against its network, and trips made by randomTrips.py, given the vehicle
// types of davn's vehicle kinds.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace davn::ingest {

// Copies the routes file `in` to `out` with the `type` of its i-th <trip>
// or <vehicle> (in file order) set to types(n)[i], n being how many it
// holds; returns n. Bad input throws davn::Error naming file:line:column.
std::size_t set_vehicle_types(const std::filesystem::path& in, const std::filesystem::path& out,
                              const std::function<std::vector<std::string>(std::size_t n)>& types);

// The first edge that a route, trip or flow of the routes file `file` names
// (edges, from, to, via) and `edges` lacks, as "FILE:LINE:COLUMN: route 'R'
// names edge 'E', which the network does not have"; nothing when all are
// there. Bad XML throws davn::Error naming file:line:column.
std::optional<std::string> unknown_route_edge(const std::filesystem::path& file, const std::set<std::string>& edges);

} // namespace davn::ingest
