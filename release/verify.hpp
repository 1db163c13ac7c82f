// SPDX-License-Identifier: MIT
#pragma once

// `davn verify BAG`: a release checked as a reader would, and optionally
// regenerated: every dataset replayed from its stored trace and config, or
// everything again from SUMO up.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace davn::release {

enum class Regenerate { none, traces, scratch };

struct VerifyOptions {
    std::filesystem::path bag;
    Regenerate regenerate = Regenerate::none;
    unsigned jobs = 1;
    bool allow_other_sumo = false;
    std::filesystem::path davn_binary;  // runs the regeneration's jobs
    bool progress = true;
};

// One finding: "ok", "MISMATCH", "MISSING" or "EXTRA", the file (or "bag",
// "sumo"), and what was checked or found.
struct Finding {
    std::string status;
    std::string what;
    std::string detail;
};

struct VerifyResult {
    std::vector<Finding> findings;
    bool ok() const;
};

// Checks, in order: the bag (declaration, every payload and tag checksum,
// Payload-Oxum, no missing or extra file); every trace and dataset against
// its layout, with its content hash recomputed; each dataset's recorded
// trace and config against the files in the bag; and what the release
// record says of each. Then regenerates, when asked. `report` is called with
// each finding as it is made. davn::Error when `bag` is no bag at all.
VerifyResult verify(const VerifyOptions& options, const std::function<void(const Finding&)>& report);

} // namespace davn::release
