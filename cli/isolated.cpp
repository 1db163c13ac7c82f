// SPDX-License-Identifier: MIT
#include "cli/isolated.hpp"

#include "common/error.hpp"
#include "common/log.hpp"
#include "common/process.hpp"

#include <fmt/format.h>

namespace davn::cli {

void run_isolated(const std::filesystem::path& file, const std::function<void()>& work) {
    auto child = Process::fork([&] {
        try {
            work();
        } catch (const std::exception& e) {
            log_line(fmt::format("davn: error: {}", e.what()));
            return exit_code_for(e);
        }
        return 0;
    });
    const auto status = child.wait();
    if (status.signal != 0) {
        throw Error(fmt::format("cannot read '{}': its HDF5 structure is corrupt (the HDF5 library stopped with {})",
                                file.string(), status.text()));
    }
    if (status.code != 0) {
        throw AlreadyReported(status.code);  // the child has said why
    }
}

} // namespace davn::cli
