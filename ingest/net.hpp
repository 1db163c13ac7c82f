// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace davn::ingest {

// One <lane> of a SUMO network file (netconvert's output).
struct NetLane {
    std::string id;        // "north_0"
    double length_m = 0.0;
};

// Every lane of `net` in file order. Bad input throws davn::Error naming
// file:line:column.
std::vector<NetLane> read_net_lanes(const std::filesystem::path& net);

} // namespace davn::ingest
