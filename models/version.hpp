// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace davn::models {

// Version of the model equations: bump it whenever any output value of a
// replay can change, so content hashes of old and new datasets differ for a
// reason that is recorded (datasets store it; sweeps' replay keys hold it).
//   1: the report's equations as read by D1-D27.
//   2: D15 takes FSPL at 1 m below 1 m (UAVs at one point gave inf energy).
inline constexpr std::int64_t model_version = 2;

} // namespace davn::models
