// SPDX-License-Identifier: MIT
#pragma once

// SUMO route files that davn rewrites: trips made by randomTrips.py, given
// the vehicle types of davn's vehicle kinds.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace davn::ingest {

// Copies the routes file `in` to `out` with the `type` of its i-th <trip>
// or <vehicle> (in file order) set to types(n)[i], n being how many it
// holds; returns n. Bad input throws davn::Error naming file:line:column.
std::size_t set_vehicle_types(const std::filesystem::path& in, const std::filesystem::path& out,
                              const std::function<std::vector<std::string>(std::size_t n)>& types);

} // namespace davn::ingest
