// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"

namespace davn::cli {

void add_inspect(CLI::App& app) {
    auto* sub = app.add_subcommand("inspect", "(not available in this build)");
    sub->callback([] { throw Error("'davn inspect' is not available in this build"); });
}

} // namespace davn::cli
