// SPDX-License-Identifier: MIT
#pragma once

// The ring scenario (report §3.1, D1, D2): its input files, how netconvert
// turns them into a network, and the numbers the run check holds a run to.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace davn::traffic {

// D2: SUMO's step, the report's sampling period.
inline constexpr std::int64_t step_ms = 400;

// D1: the road. The scenario files draw it; these are what a recorded run
// is checked against: every front bumper within the carriageway's band,
// the middle line plus or minus half of the lanes.
inline constexpr double ring_radius_m = 637.0;
inline constexpr int ring_lanes = 3;
inline constexpr double lane_width_m = 3.2;
inline constexpr double ring_half_width_m = 0.5 * ring_lanes * lane_width_m;
// 2 pi 637 m as the report rounds it: vehicles = round(density * 4.002).
inline constexpr double ring_length_km = 4.002;

// The scenario's input files, copied into RUN_DIR/scenario/.
inline constexpr std::array<const char*, 3> scenario_files = {"ring.nod.xml", "ring.edg.xml", "vtypes.add.xml"};
// The ring's edges in driving order (ring.edg.xml).
inline constexpr std::array<const char*, 2> ring_edge_ids = {"north", "south"};

// No vType goes faster (vtypes.add.xml sets maxSpeed to at most this): it
// bounds how many times a route must repeat to last the run.
inline constexpr double max_vehicle_speed_mps = 200.0 / 3.6;

// netconvert's arguments, run in the run folder (part of the scenario hash).
const std::vector<std::string>& netconvert_options();

// The ring scenario of davn's data folder (data_dir()/scenarios/ring).
std::filesystem::path default_scenario_dir();

// sha256 over the scenario's input files (name and content, in name order)
// and the netconvert options: two runs with equal hashes drive SUMO from
// the same road and vehicle types.
std::string scenario_hash(const std::filesystem::path& scenario_dir);

// One edge of the ring in driving order, with its lane length from the net.
struct RingEdge {
    std::string id;
    double length_m = 0.0;
};

struct NetLane;

// The ring's edges with the length of their lane 0, from the lanes of the
// network `net` that netconvert wrote; davn::Error naming the net when one
// is missing.
std::vector<RingEdge> ring_from_lanes(const std::vector<NetLane>& lanes, const std::filesystem::path& net);

} // namespace davn::traffic
