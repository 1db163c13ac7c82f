// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace davn::ingest {

// What a quick pass over a SUMO FCD file (.xml or .xml.gz) finds: enough to
// tell a complete run from a cut-off one without parsing the XML properly.
struct FcdScan {
    std::vector<std::int64_t> times_ms;     // each <timestep time=...>, in milliseconds
    std::vector<std::uint32_t> vehicles;    // <vehicle> records in that timestep
    bool closed = false;                    // </fcd-export> seen
    bool intact = true;                     // false: the gzip stream is cut off or corrupt
    double radius_min_m = 0.0;              // min and max of hypot(x, y) over all records
    double radius_max_m = 0.0;              // (both 0 when there is no record)
    std::uint64_t records = 0;
    std::uint64_t bytes = 0;                // decompressed size
};

// Streams the file through zlib (which reads plain files too) and scans the
// text for timestep, vehicle x/y and the closing tag. Throws davn::Error
// when the file cannot be opened or a time attribute is not a decimal.
FcdScan scan_fcd(const std::filesystem::path& path);

} // namespace davn::ingest
