// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace davn::ingest {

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

// Ids of the vehicle types declared with vClass="emergency" in SUMO route or
// additional files, in file order.
std::vector<std::string> emergency_types(const std::vector<std::filesystem::path>& files);

} // namespace davn::ingest
