// SPDX-License-Identifier: MIT
#pragma once

// A scenario: a folder of standard SUMO inputs (docs/SCENARIOS.md). Its
// network is one *.net.xml, or plain XML (*.nod.xml + *.edg.xml, optional
// *.con.xml and *.typ.xml), or one OpenStreetMap *.osm; its demand its own
// *.rou.xml, or what davn makes (density on a loop, trips at a rate); an
// optional scenario.toml says what SUMO's files cannot.

#include "common/road.hpp"
#include "traffic/parameters.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace davn::traffic {

// D2: SUMO's step, the report's sampling period.
inline constexpr std::int64_t step_ms = 400;

// No vType of davn's goes faster (vtypes.add.xml sets maxSpeed to at most
// this): it bounds how many times a loop route must repeat to last the run.
inline constexpr double max_vehicle_speed_mps = 200.0 / 3.6;

// The scenario description's file name, and the name davn's vehicle types
// have in a run folder that needs them.
inline constexpr const char* scenario_file_name = "scenario.toml";
inline constexpr const char* default_vtypes_file_name = "vtypes.add.xml";

enum class NetworkKind { net, plain, osm };
std::string_view to_string(NetworkKind k) noexcept;  // "net" | "plain" | "osm"

// The vType ids davn gives the vehicles of demand it makes, by kind.
struct VehicleTypes {
    std::string ordinary = "ordinary", aggressive = "aggressive", emergency = "emergency";
};

struct Scenario {
    std::filesystem::path dir;
    std::string name;         // scenario.toml's name, else the network file's ("town" of town.osm)
    std::string description;
    // Every regular file of the folder (subfolders too, hidden ones not), by
    // path relative to it, in byte order: what a run copies and the hash covers.
    std::vector<std::string> files;

    NetworkKind network = NetworkKind::plain;
    std::vector<std::string> network_files;  // net: the .net.xml; plain: .nod, .edg[, .con, .typ]; osm: the .osm
    std::vector<std::string> route_files;       // *.rou.xml
    std::vector<std::string> additional_files;  // *.add.xml

    Demand demand = Demand::density;
    // Demand by density: the closed loop of edges every vehicle circulates
    // on, and its length as the amount's unit (default: the loop's lane 0
    // lengths in the network).
    std::vector<std::string> loop_edges;
    std::optional<double> loop_length_km;
    VehicleTypes vehicle_types;
    // Types whose vehicles count as emergency beside vClass="emergency" (D2).
    std::vector<std::string> emergency_types;

    // netconvert's arguments, run in the run folder (inputs under scenario/),
    // with "${SUMO_HOME}" for SUMO's data folder; empty for a .net.xml.
    std::vector<std::string> netconvert_args;
    // The replay defaults of scenario.toml's [replay] table, as TOML text.
    std::string replay;

    // sha256 over the files (name and digest) and the netconvert arguments:
    // two runs with equal hashes drive SUMO from the same inputs.
    std::string sha256;
};

// Reads the scenario folder `dir`; davn::Error naming the folder or file
// (and line) for a folder without a network, with two, a scenario.toml
// that is not valid, or demand that cannot be made.
Scenario load_scenario(const std::filesystem::path& dir);

// The scenario hash of a ring run made before scenarios (manifests before
// davn-traffic-run/4): its three files and netconvert options, under the
// folder `dir` (a run folder's scenario/).
std::string legacy_ring_hash(const std::filesystem::path& dir);

// The ring scenario of davn's data folder (data_dir()/scenarios/ring).
std::filesystem::path default_scenario_dir();

// davn's vehicle types, the report's (D2): the ring's vtypes.add.xml, which
// demand davn makes uses in a scenario without *.add.xml of its own.
std::filesystem::path default_vtypes_file();
// Whether a run of `s` uses them (part of the scenario's hash then).
bool uses_default_vtypes(const Scenario& s);

// What a run of `parameters` needs and the scenario does not give, or a
// parameter of another demand kind given (its flag named in `given`):
// davn::UsageError naming the scenario and the parameter it takes.
void check_demand(const Scenario& s, const std::vector<std::string>& given);

// One edge of a loop in driving order, with its lane 0 length and lanes
// from the network.
struct LoopEdge {
    std::string id;
    double length_m = 0.0;
    int lanes = 1;
};

// The scenario's loop edges on its network's road; davn::Error naming the
// edge and scenario.toml for one the road lacks.
std::vector<LoopEdge> loop_on_road(const Scenario& s, const Road& road);

} // namespace davn::traffic
