// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace davn::release {

// Writes `archive` (.tar.gz) of the folder `dir` with its entries under
// `top`/, deterministically: entries sorted by name, every mtime `mtime`
// (seconds since 1970), owner and group 0, modes 644 and 755, gzip without
// name or timestamp (GNU tar and gzip, Debian's essential packages). Under
// a temporary name renamed when complete; an existing archive is refused
// unless `force`.
void write_archive(const std::filesystem::path& dir, const std::filesystem::path& archive, const std::string& top,
                   std::int64_t mtime, bool force);

} // namespace davn::release
