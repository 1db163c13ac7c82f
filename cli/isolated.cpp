// SPDX-License-Identifier: MIT
#include "cli/isolated.hpp"

#include "common/error.hpp"
#include "common/process.hpp"

#include <fmt/format.h>

namespace davn::cli {

void run_isolated(const std::filesystem::path& file, const std::function<void()>& work) {
    ExitStatus status;
    // The child's outcome: "0", or its exit code and message on two lines.
    const auto outcome = run_forked(
        [&] {
            try {
                work();
                return std::string("0");
            } catch (const std::exception& e) {
                return fmt::format("{}\n{}", exit_code_for(e), e.what());
            }
        },
        status);
    if (!outcome) {
        throw Error(fmt::format("cannot read '{}': its HDF5 structure is corrupt (the reader ended with {})",
                                file.string(), status.text()));
    }
    if (*outcome == "0") {
        return;
    }
    const auto nl = outcome->find('\n');
    const auto message = outcome->substr(nl + 1);
    if (outcome->substr(0, nl) == "2") {
        throw UsageError(message);
    }
    throw Error(message);
}

} // namespace davn::cli
