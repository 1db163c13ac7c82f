// SPDX-License-Identifier: MIT
#include "ingest/fcd_tail.hpp"

#include "ingest/fcd_chunk.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <vector>

namespace davn::ingest::detail {

Tail read_tail(const char* b, const char* e) {
    Tail tail;
    // </fcd-export>, then only white space.
    const char* t = e;
    while (t > b && is_space(t[-1])) --t;
    if (t > b && t[-1] == '>') {
        const char* q = t - 1;
        while (q > b && is_space(q[-1])) --q;
        static constexpr std::string_view tag = "</fcd-export";
        if (static_cast<std::size_t>(q - b) >= tag.size() && std::memcmp(q - tag.size(), tag.data(), tag.size()) == 0) {
            tail.closed = static_cast<std::size_t>(q - tag.size() - b);
            return tail;
        }
    }
    const char* cut = last_timestep_start(b, e);
    if (cut == e) return tail;  // no timestep starts: nothing in the tail counts
    tail.complete = static_cast<std::size_t>(cut - b);
    // The last timestep counts if it is closed (<timestep .../> or
    // </timestep>) and parses on its own.
    const char* gt = std::find(cut, e, '>');
    const char* end = nullptr;
    if (gt != e && gt[-1] == '/') {
        end = gt + 1;
    } else {
        const char* c = find(cut, e, "</timestep>");
        if (c != e) end = c + 11;
    }
    if (end) {
        pugi::xml_document probe;
        std::vector<char> copy(cut, end);
        if (probe.load_buffer_inplace(copy.data(), copy.size(), parse_flags, pugi::encoding_utf8))
            tail.last = static_cast<std::size_t>(end - cut);
    }
    return tail;
}

} // namespace davn::ingest::detail
