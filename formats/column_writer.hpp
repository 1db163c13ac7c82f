// SPDX-License-Identifier: MIT
#pragma once

// One column of a file being written, hashed on the way: its digest
// (h5::digest_attribute, the sha256 of its values as Dataset::read_bytes
// gives them) and the file's content hash need not read it back. Not for
// use outside formats/.

#include "common/sha256.hpp"
#include "formats/h5.hpp"
#include "formats/hash.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace davn::formats::detail {

// Adds values to `h` as Dataset::read_bytes gives them: numbers as their
// bytes, strings as their text each followed by NUL.
template <class T> void hash_values(Sha256& h, std::span<const T> values) {
    if constexpr (std::is_same_v<T, std::string>) {
        for (const auto& s : values) {
            h.update(s);
            h.update(std::string_view("\0", 1));
        }
    } else {
        h.update(std::as_bytes(values));
    }
}

template <class T> std::string values_digest(std::span<const T> values) {
    Sha256 h;
    hash_values(h, values);
    return h.hex_digest();
}

template <class T> class ColumnWriter {
public:
    ColumnWriter() = default;
    // Opened in place: a moved Sha256 would leak its context.
    ColumnWriter(const ColumnWriter&) = delete;
    ColumnWriter& operator=(const ColumnWriter&) = delete;

    // Appends to the extensible `ds` and to `copies` (scales of other groups
    // that hold the same values): in whole chunks of `chunk` values, gathered
    // so that HDF5 never rewrites a partial chunk, or as given (0).
    void open(h5::Dataset ds, std::size_t chunk = 0) {
        m_ds = std::move(ds);
        m_chunk = chunk;
        m_buf.reserve(chunk);
    }
    void add_copy(h5::Dataset copy) { m_copies.push_back(std::move(copy)); }

    bool is_open() const noexcept { return m_ds.valid(); }
    h5::Dataset& dataset() noexcept { return m_ds; }

    void add(std::span<const T> v) {
        if (v.empty()) return;
        hash_values(m_sha, v);
        if (m_chunk == 0) return append(v);
        std::size_t i = 0;
        while (i < v.size()) {
            const auto k = std::min(m_chunk - m_buf.size(), v.size() - i);
            m_buf.insert(m_buf.end(), v.begin() + static_cast<std::ptrdiff_t>(i),
                         v.begin() + static_cast<std::ptrdiff_t>(i + k));
            i += k;
            if (m_buf.size() == m_chunk) {
                append(m_buf);
                m_buf.clear();
            }
        }
    }

    // Values the caller wrote whole (a fixed axis): hashed only.
    void written(std::span<const T> v) { hash_values(m_sha, v); }

    // Appends what is gathered and stores the digest of all values, on the
    // copies too; returns it.
    std::string finish() {
        if (!m_buf.empty()) append(m_buf);
        m_buf.clear();
        auto digest = m_sha.hex_digest();
        m_ds.set_attr(h5::digest_attribute, digest);
        for (auto& c : m_copies) c.set_attr(h5::digest_attribute, digest);
        return digest;
    }

    // Lets go of the datasets, so that the file can close.
    void release() {
        m_ds = {};
        m_copies.clear();
    }

private:
    void append(std::span<const T> v) {
        if constexpr (std::is_same_v<T, std::string>) {
            m_ds.append_strings(v);
            for (auto& c : m_copies) c.append_strings(v);
        } else {
            m_ds.append(v);
            for (auto& c : m_copies) c.append(v);
        }
    }

    h5::Dataset m_ds;
    std::vector<h5::Dataset> m_copies;
    std::size_t m_chunk = 0;
    std::vector<T> m_buf;
    Sha256 m_sha;
};

} // namespace davn::formats::detail
