// SPDX-License-Identifier: MIT
#pragma once

// The FCD reader's workers (ingest/fcd_reader.hpp, FcdOptions::threads):
// chunks parsed a few ahead of the merge, handed out and taken back in file
// order, memory bounded by the number of slots. Internal to ingest/.

#include "common/handover.hpp"
#include "ingest/fcd_chunk.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <thread>
#include <vector>

namespace davn::ingest::detail {

class ChunkPool {
public:
    ChunkPool(const Namer& namer, unsigned workers, bool dom_only);
    ~ChunkPool();
    ChunkPool(const ChunkPool&) = delete;
    ChunkPool& operator=(const ChunkPool&) = delete;

    bool full() const noexcept { return m_held == m_slots.size(); }
    bool empty() const noexcept { return m_held == 0; }

    // Queues a copy of [b, b + n) at `offset`; the pool must not be full.
    void submit(const char* b, std::size_t n, std::uint64_t offset);
    // The oldest chunk, once parsed (`wait`), or nullptr when it is not yet.
    Chunk* oldest(bool wait);
    // Frees the oldest chunk's slot, once merged.
    void release();

private:
    struct Slot {
        explicit Slot(const Namer& namer) : chunk(namer) {}
        Chunk chunk;
        Handover<bool> parsed{1};  // a worker's word that the chunk is parsed
        bool ready = false;        // that word taken by the merge
    };

    // Only the merging thread touches the slots' order and `ready`.
    std::deque<Slot> m_slots;
    std::size_t m_next_in = 0, m_next_out = 0, m_held = 0;
    Handover<std::size_t> m_queue;  // slots to parse, taken by any worker
    std::vector<std::thread> m_threads;
};

} // namespace davn::ingest::detail
