// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

namespace davn {

std::string_view version() noexcept;     // "0.1.0"
std::string_view git_commit() noexcept;  // `git describe` of the source tree, or "unknown"

} // namespace davn
