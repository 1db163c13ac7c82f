// SPDX-License-Identifier: MIT
#pragma once

// The SUMO programs davn runs, and their versions.

#include <filesystem>
#include <string>

namespace davn::traffic {

// sumo (or the program named by DAVN_SUMO) and netconvert (DAVN_NETCONVERT);
// davn::Error saying how to install them when there is none.
std::filesystem::path require_sumo();
std::filesystem::path require_netconvert();

// The first line `PROGRAM --version` prints ("Eclipse SUMO sumo Version
// 1.15.0"), or "unknown".
std::string program_version(const std::filesystem::path& program);

// The version of the sumo that a traffic run would use: what enters job keys.
std::string sumo_version();

} // namespace davn::traffic
