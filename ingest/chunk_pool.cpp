// SPDX-License-Identifier: MIT
#include "ingest/chunk_pool.hpp"

#include <cstring>
#include <pthread.h>

namespace davn::ingest::detail {

ChunkPool::ChunkPool(const Namer& namer, unsigned workers, bool dom_only) : m_queue(2 * workers + 1) {
    for (unsigned i = 0; i < 2 * workers + 1; ++i) m_slots.emplace_back(namer).chunk.dom_only = dom_only;
    for (unsigned i = 0; i < workers; ++i)
        m_threads.emplace_back([this] {
            pthread_setname_np(pthread_self(), "davn-parse");
            while (const auto next = m_queue.pop()) {
                auto& slot = m_slots[*next];
                slot.chunk.parse();  // keeps its error in the chunk
                slot.parsed.push(true);
            }
        });
}

ChunkPool::~ChunkPool() {
    m_queue.stop();
    for (auto& t : m_threads) t.join();
}

void ChunkPool::submit(const char* b, std::size_t n, std::uint64_t offset) {
    auto& c = m_slots[m_next_in].chunk;
    if (c.text.size() < n) c.text.resize(n);  // grows once, reused after
    std::memcpy(c.text.data(), b, n);
    c.data = c.text.data();
    c.size = n;
    c.offset = offset;
    m_queue.push(m_next_in);
    m_next_in = (m_next_in + 1) % m_slots.size();
    ++m_held;
}

Chunk* ChunkPool::oldest(bool wait) {
    if (m_held == 0) return nullptr;
    auto& slot = m_slots[m_next_out];
    if (!slot.ready) slot.ready = (wait ? slot.parsed.pop() : slot.parsed.try_pop()).has_value();
    return slot.ready ? &slot.chunk : nullptr;
}

void ChunkPool::release() {
    m_slots[m_next_out].ready = false;
    m_next_out = (m_next_out + 1) % m_slots.size();
    --m_held;
}

} // namespace davn::ingest::detail
