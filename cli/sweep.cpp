// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"

namespace davn::cli {

void add_sweep(CLI::App& app) {
    auto* sub = app.add_subcommand("sweep", "(not available in this build)");
    sub->callback([] { throw Error("'davn sweep' is not available in this build"); });
}

} // namespace davn::cli
