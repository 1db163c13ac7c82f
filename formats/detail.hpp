// SPDX-License-Identifier: MIT
#pragma once

// What the trace and dataset layouts share inside formats/: their optional
// traffic_* attributes. Not for use outside formats/.

#include "formats/h5.hpp"
#include "formats/layout.hpp"
#include "traffic/run.hpp"

#include <optional>

namespace davn::formats::detail {

// The traffic_* attributes (formats/trace.hpp, for_each_traffic_attribute),
// optional in both layouts: added to a table, written when there is a run,
// read back when the file has them.
void append_traffic_attributes(Table& table);
void write_traffic_attributes(h5::Object& root, const std::optional<traffic::RunInputs>& traffic);
std::optional<traffic::RunInputs> read_traffic_attributes(const h5::Object& root);

} // namespace davn::formats::detail
