// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace davn::ingest {

class FcdReader;

// One <collision> of SUMO's collision output, as written.
struct Collision {
    double time = 0.0;
    std::string collider, victim;   // vehicle ids
    std::string type;               // "collision", "frontal", "side", ...; "" when absent
    std::string lane;
    double pos = 0.0, collider_speed = 0.0, victim_speed = 0.0;  // NaN when absent
    std::string where;              // "collisions.xml:12:5", for messages
};

struct CollisionLog {
    std::string file_name;  // without folder
    std::string sha256;     // of the file's bytes
    std::vector<Collision> rows;
};

// Reads a whole collision file (.xml or .xml.gz; these are small). Bad input
// throws davn::Error naming file:line:column.
CollisionLog read_collisions(const std::filesystem::path& path);
CollisionLog parse_collisions(std::string text, const std::string& name);

// The collisions of a log joined to the FCD they happened in, as a trace
// stores them (/collisions).
struct CollisionColumns {
    std::vector<double> time;
    std::vector<std::int32_t> step;  // index into the steps, -1 when no step has that time
    std::vector<std::int32_t> collider, victim;  // vehicle indices
    std::vector<std::string> type, lane;
    std::vector<double> pos, collider_speed, victim_speed;

    std::size_t size() const noexcept { return time.size(); }
};

// Joins each collision to the FCD that `fcd` has read: its collider and
// victim to the vehicles, its time to the steps. davn::Error naming the
// collision's place when a vehicle is not in the FCD or times decrease.
CollisionColumns join_collisions(const CollisionLog& log, const FcdReader& fcd);

// Ids of the vehicle types declared with vClass="emergency" in SUMO route or
// additional files, in file order.
std::vector<std::string> emergency_types(const std::vector<std::filesystem::path>& files);

} // namespace davn::ingest
