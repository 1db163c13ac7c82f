// SPDX-License-Identifier: MIT
#include "common/error.hpp"

namespace davn {

int exit_code_for(const std::exception& e) noexcept {
    if (dynamic_cast<const UsageError*>(&e) != nullptr) {
        return 2;
    }
    return 1;
}

} // namespace davn
