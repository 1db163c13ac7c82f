// SPDX-License-Identifier: MIT
#pragma once

// The end of an FCD's text, once every whole chunk is parsed: closed by
// </fcd-export>, or cut short (a run killed, a file truncated), and then
// which of its timesteps are complete. Internal to ingest/.

#include <cstddef>
#include <optional>

namespace davn::ingest::detail {

struct Tail {
    // Closed: the bytes before </fcd-export>.
    std::optional<std::size_t> closed;
    // Cut short: the bytes of whole timesteps before the last one starts
    // (0 when no timestep starts in the tail), and the length of that last
    // timestep when it is closed and well formed (0 otherwise).
    std::size_t complete = 0;
    std::size_t last = 0;
};

// The tail [b, e): what is left of the text when the input ends.
Tail read_tail(const char* b, const char* e);

} // namespace davn::ingest::detail
