// SPDX-License-Identifier: MIT
#include "pipeline/steps.hpp"

#include <algorithm>
#include <future>

namespace davn::pipeline {

namespace {

// Steps read from the trace at a time: the record buffers are sized for one
// such block and reused, so memory stays flat over an hour of traffic.
constexpr std::uint64_t block_steps = 512;

} // namespace

void for_each_step(const formats::TraceReader& trace, const ingest::RecordSelection& columns,
                   const std::function<void(std::uint64_t, const formats::TraceRecords&, std::size_t, std::size_t)>& on_step,
                   const std::function<void(std::uint64_t)>& on_block) {
    const std::uint64_t T = trace.step_count();
    // Two record buffers: the next block is read while this one is handled
    // (formats::h5 serialises the library's calls).
    formats::TraceRecords blocks[2];
    const auto read_block = [&](std::uint64_t b0, formats::TraceRecords& into) {
        trace.read_steps(b0, std::min(T, b0 + block_steps) - b0, into, columns);
    };
    if (T > 0) {
        read_block(0, blocks[0]);
    }
    for (std::uint64_t b0 = 0, k = 0; b0 < T; b0 += block_steps, ++k) {
        const std::uint64_t b1 = std::min(T, b0 + block_steps);
        const auto& rec = blocks[k % 2];
        std::future<void> next;
        if (b1 < T) {
            next = std::async(std::launch::async, read_block, b1, std::ref(blocks[(k + 1) % 2]));
        }
        for (std::uint64_t t = b0; t < b1; ++t) {
            const auto first = static_cast<std::size_t>(rec.offset[t - b0]);
            on_step(t, rec, first, static_cast<std::size_t>(rec.offset[t - b0 + 1]) - first);
        }
        if (next.valid()) {
            next.get();  // rethrows a read error
        }
        if (on_block) {
            on_block(b1);
        }
    }
}

} // namespace davn::pipeline
