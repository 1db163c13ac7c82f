// SPDX-License-Identifier: MIT
#pragma once

// The one hand-over between threads: a bounded queue from the threads that
// make items to the threads that use them. push() waits for room and pop()
// for an item, so memory stays bounded whichever side is faster.
//
// Each side can end it:
// - close(): no more items; pop() returns the ones left, then nothing.
// - fail(e): pop() returns the items left, then throws e; push() throws e
//   at once. Ignored once closed: the end came already.
// - stop(): everyone stops now: push() drops its item, pop() returns
//   nothing, neither waits.
//
// Buffers are reused, not allocated again, by handing them back on a second
// Handover of spares: the user pops a full buffer, uses it, and pushes it
// back on the spares, which the maker pops before filling one.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

namespace davn {

template <class T> class Handover {
public:
    explicit Handover(std::size_t capacity) : m_ring(capacity == 0 ? 1 : capacity) {}
    Handover(const Handover&) = delete;
    Handover& operator=(const Handover&) = delete;

    // Waits for room; false once stopped (the item is dropped).
    bool push(T item) {
        std::unique_lock lock(m_mutex);
        m_cv.wait(lock, [&] { return m_failure || m_stopped || m_size < m_ring.size(); });
        if (m_failure) std::rethrow_exception(m_failure);
        if (m_stopped) return false;
        m_ring[(m_head + m_size) % m_ring.size()] = std::move(item);
        ++m_size;
        m_cv.notify_all();
        return true;
    }

    // Waits for an item; nothing once closed and drained, or stopped.
    // Rethrows a failure once the items before it are taken.
    std::optional<T> pop() {
        std::unique_lock lock(m_mutex);
        m_cv.wait(lock, [&] { return m_size > 0 || m_closed || m_failure || m_stopped; });
        return take();
    }

    // pop() without waiting: nothing when no item is there now.
    std::optional<T> try_pop() {
        std::lock_guard lock(m_mutex);
        if (m_size == 0 && !m_closed && !m_failure) return std::nullopt;
        return take();
    }

    void close() {
        std::lock_guard lock(m_mutex);
        m_closed = true;
        m_cv.notify_all();
    }

    void fail(std::exception_ptr e) {
        std::lock_guard lock(m_mutex);
        if (m_closed || m_failure) return;
        m_failure = std::move(e);
        m_cv.notify_all();
    }

    void stop() {
        std::lock_guard lock(m_mutex);
        m_stopped = true;
        m_cv.notify_all();
    }

private:
    std::optional<T> take() {
        if (m_stopped) return std::nullopt;
        if (m_size == 0) {
            if (m_failure) std::rethrow_exception(m_failure);
            return std::nullopt;
        }
        std::optional<T> item(std::move(m_ring[m_head]));
        m_head = (m_head + 1) % m_ring.size();
        --m_size;
        m_cv.notify_all();
        return item;
    }

    std::mutex m_mutex;
    std::condition_variable m_cv;
    std::vector<T> m_ring;
    std::size_t m_head = 0, m_size = 0;
    bool m_closed = false, m_stopped = false;
    std::exception_ptr m_failure;
};

} // namespace davn
