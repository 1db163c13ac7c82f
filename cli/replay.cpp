// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"

namespace davn::cli {

void add_replay(CLI::App& app) {
    auto* sub = app.add_subcommand("replay", "(not available in this build)");
    sub->callback([] { throw Error("'davn replay' is not available in this build"); });
}

} // namespace davn::cli
