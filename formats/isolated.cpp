// SPDX-License-Identifier: MIT
#include "formats/isolated.hpp"

#include "common/error.hpp"
#include "common/process.hpp"

#include <fmt/format.h>

namespace davn::formats {

std::string read_isolated(const std::filesystem::path& file, const std::function<std::string()>& work) {
    ExitStatus status;
    // The child's outcome: "0" and what `work` returned, or its exit code and
    // message, each after a newline.
    const auto outcome = run_forked(
        [&] {
            try {
                return "0\n" + work();
            } catch (const std::exception& e) {
                return fmt::format("{}\n{}", exit_code_for(e), e.what());
            }
        },
        status);
    if (!outcome) {
        throw Error(fmt::format("cannot read '{}': the reader ended with {}, as HDF5 does on a file whose "
                                "structure is damaged ('davn validate {}' checks it)",
                                file.string(), status.text(), file.string()));
    }
    const auto nl = outcome->find('\n');
    const auto code = outcome->substr(0, nl), rest = outcome->substr(nl + 1);
    if (code == "0") {
        return rest;
    }
    if (code == "2") {
        throw UsageError(rest);
    }
    throw Error(rest);
}

} // namespace davn::formats
