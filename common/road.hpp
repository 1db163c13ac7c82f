// SPDX-License-Identifier: MIT
#pragma once

// The road of a scenario (D31): what ingest reads from a SUMO network,
// what a trace stores, and what placements and plots work over, without
// the network file.

#include <string>
#include <vector>

namespace davn {

// One non-internal lane of the network, as SUMO draws it: its shape, a
// polyline in the network's (converted) coordinates.
struct RoadLane {
    std::string id;    // "north_0"
    std::string edge;  // "north"
    int index = 0;     // the lane's index on its edge, 0 the rightmost
    double length_m = 0.0;
    std::vector<double> x_m, y_m;  // the shape's points, at least two

    bool operator==(const RoadLane&) const = default;
};

// An axis-aligned box: the network's converted boundary (convBoundary), or
// the vehicles' extent when there is no network.
struct Area {
    double x_min_m = 0.0, y_min_m = 0.0, x_max_m = 0.0, y_max_m = 0.0;

    bool operator==(const Area&) const = default;
};

struct Road {
    enum class AreaSource { network, vehicles };

    // In the network's order (by edge id, then lane index, as netconvert
    // writes them); empty when the area came from the vehicles.
    std::vector<RoadLane> lanes;
    Area area;
    AreaSource area_source = AreaSource::network;

    bool operator==(const Road&) const = default;
};

} // namespace davn
