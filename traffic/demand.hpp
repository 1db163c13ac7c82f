// SPDX-License-Identifier: MIT
#pragma once

// The vehicles of one run in its folder, by the scenario's demand kind:
// by density, davn's routes round the scenario's loop; by scale, the
// scenario's own routes (SUMO's --scale); by rate, trips made by SUMO's
// randomTrips.py with the run's seed, given davn's vehicle kinds.

#include "common/road.hpp"
#include "traffic/run.hpp"
#include "traffic/scenario.hpp"
#include "traffic/sumo.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace davn::traffic {

struct Demanded {
    // The vehicles of each kind, when davn made them (density, rate).
    std::optional<VehicleCounts> counts;
    // What the run's SUMO reads beside its network, relative to the run folder.
    std::vector<std::string> route_files, additional_files;
    // Every timestep holds all vehicles (a closed loop from t = 0).
    bool constant_vehicles = false;
    // The log of the program that failed, when one did (randomTrips.log).
    std::string failed_log;
};

// Makes the demand of a run of `p` in the run folder `dir`, whose network
// is `road` and whose scenario files are under dir/scenario; why not, or
// nothing.
std::optional<std::string> make_demand(const Scenario& s, const Parameters& p, const Road& road,
                                       const std::filesystem::path& dir, const Environment& env, RunReader& reader,
                                       Demanded& out);

} // namespace davn::traffic
