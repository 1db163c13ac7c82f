// SPDX-License-Identifier: MIT
#pragma once

// The record of the traffic run that made a trace, as the trace and the
// datasets made from it store it: root attributes traffic_*, optional, as
// the layout describes them. formats/ stores them as they are given; what
// they mean is the traffic stage's (traffic/parameters.hpp), and pipeline/
// turns one into the other (pipeline/traffic.hpp).

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace davn::formats {

inline constexpr std::string_view run_attribute_prefix = "traffic_";

struct RunAttribute {
    using Value = std::variant<double, std::int64_t, std::uint64_t, std::string>;
    std::string name;  // traffic_KEY, as the layout describes it
    Value value;

    bool operator==(const RunAttribute&) const = default;
};

// In the order they are written; empty for FCD recorded elsewhere.
using RunRecord = std::vector<RunAttribute>;

} // namespace davn::formats
