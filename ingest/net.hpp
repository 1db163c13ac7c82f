// SPDX-License-Identifier: MIT
#pragma once

// SUMO network files (netconvert's .net.xml, or .net.xml.gz): the road of a
// scenario (D31) and the lanes a traffic run measures.

#include "common/road.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace davn::ingest {

// The road of the network `net`: every lane of every edge that is not
// internal (<edge function="internal">, the junctions' inner lanes), in
// file order, with its id, edge, index, length and shape (SUMO's "x,y x,y
// ...", a third coordinate z dropped); the area is <location convBoundary>,
// area_source network. A DOM parse: networks are small beside their FCD.
// Bad input (not XML, no <net>, a lane without id, index, length or shape,
// a shape of fewer than two points, a malformed number, no <location>)
// throws davn::Error naming file:line:column; a missing file names it.
davn::Road read_net_road(const std::filesystem::path& net);

} // namespace davn::ingest
