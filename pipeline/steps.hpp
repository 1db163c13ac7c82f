// SPDX-License-Identifier: MIT
#pragma once

// Streaming a trace step by step: what the replay and the trajectory
// export share.

#include "formats/trace.hpp"

#include <cstdint>
#include <functional>

namespace davn::pipeline {

// Calls on_step(t, records, first, n) for every step t of the trace in
// order: the step owns records[first .. first + n) of the given columns.
// Steps are read in blocks into reused buffers, the next block on a second
// thread while this one is handled; on_block(steps done) follows each block.
void for_each_step(const formats::TraceReader& trace, const ingest::RecordSelection& columns,
                   const std::function<void(std::uint64_t t, const formats::TraceRecords& records, std::size_t first,
                                            std::size_t n)>& on_step,
                   const std::function<void(std::uint64_t steps_done)>& on_block = {});

} // namespace davn::pipeline
