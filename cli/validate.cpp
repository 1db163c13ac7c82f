// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"

namespace davn::cli {

void add_validate(CLI::App& app) {
    auto* sub = app.add_subcommand("validate", "(not available in this build)");
    sub->callback([] { throw Error("'davn validate' is not available in this build"); });
}

} // namespace davn::cli
