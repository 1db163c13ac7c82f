// SPDX-License-Identifier: MIT
#pragma once

// What the trace and dataset layouts share inside formats/: their optional
// traffic_* attributes (formats/run_record.hpp). Not for use outside
// formats/.

#include "formats/h5.hpp"
#include "formats/layout.hpp"
#include "formats/run_record.hpp"

namespace davn::formats::detail {

// The run record's attributes as `layout` describes them: added to a table,
// written (each must be described, with its type: davn::Error otherwise),
// read back in the description's order when the file has them.
void append_run_attributes(Table& table, const Layout& layout);
void write_run_record(h5::Object& root, const Layout& layout, const RunRecord& record);
RunRecord read_run_record(const h5::Object& root, const Layout& layout);

} // namespace davn::formats::detail
