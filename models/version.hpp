// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace davn::models {

// Version of the model equations: bump it whenever any output value of a
// replay can change, so content hashes of old and new datasets differ for a
// reason that is recorded (datasets store it; sweeps' replay keys hold it).
inline constexpr std::int64_t model_version = 1;

} // namespace davn::models
