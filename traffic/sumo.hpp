// SPDX-License-Identifier: MIT
#pragma once

// The SUMO programs davn runs, and their versions.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace davn::traffic {

// sumo (or the program named by DAVN_SUMO) and netconvert (DAVN_NETCONVERT);
// davn::Error saying how to install them when there is none.
std::filesystem::path require_sumo();
std::filesystem::path require_netconvert();

// SUMO's data folder: $SUMO_HOME, else Debian's /usr/share/sumo; davn::Error
// when neither exists.
std::filesystem::path sumo_home();

// SUMO's randomTrips.py (DAVN_RANDOM_TRIPS, else SUMO_HOME/tools) and the
// python3 that runs it; davn::Error saying how to install them.
std::filesystem::path require_random_trips();
std::filesystem::path require_python();

// The first line `PROGRAM --version` prints ("Eclipse SUMO sumo Version
// 1.15.0"), or "unknown".
std::string program_version(const std::filesystem::path& program);

// The version of the sumo that a traffic run would use: what enters job keys.
std::string sumo_version();

// SUMO and netconvert date every output ("generated on ...") and log their
// wall time; no option turns that off in 1.15. Run under libfaketime with the
// clock frozen at the Unix epoch (UTC), the same job gives the same bytes.
inline constexpr const char* frozen_clock = "1970-01-01 00:00:00";

// The environment that freezes the clock for a SUMO program; davn::Error
// saying how to install libfaketime when it is missing (DAVN_FAKETIME_LIB
// names another copy).
using Environment = std::vector<std::pair<std::string, std::optional<std::string>>>;
Environment frozen_clock_env();

} // namespace davn::traffic
