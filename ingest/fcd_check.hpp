// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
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
    double x_min_m = 0.0, y_min_m = 0.0;    // the records' extent (all 0 when
    double x_max_m = 0.0, y_max_m = 0.0;    // there is no record)
    std::uint64_t records = 0;
    std::uint64_t bytes = 0;                // decompressed size
};

// The scan as the text arrives, in pieces of any size: for davn traffic,
// which scans SUMO's FCD on its way into the stored file. Throws
// davn::Error when a time attribute is not a decimal or a vehicle lacks
// x, y, naming `name`.
class FcdScanner {
public:
    explicit FcdScanner(std::string name);
    ~FcdScanner();
    FcdScanner(const FcdScanner&) = delete;
    FcdScanner& operator=(const FcdScanner&) = delete;

    void feed(std::string_view text);
    // The scan of everything fed (an unfinished last tag is not counted).
    const FcdScan& finish();

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

// Streams the file (ByteStream: plain or gzip) into an FcdScanner. Throws davn::Error when the file cannot be opened or its
// text cannot be scanned.
FcdScan scan_fcd(const std::filesystem::path& path);

} // namespace davn::ingest
