// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"

namespace davn::cli {

void add_traffic(CLI::App& app) {
    auto* sub = app.add_subcommand("traffic", "(not available in this build)");
    sub->callback([] { throw Error("'davn traffic' is not available in this build"); });
}

} // namespace davn::cli
