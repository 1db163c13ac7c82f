// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"

namespace davn::cli {

void add_ingest(CLI::App& app) {
    auto* sub = app.add_subcommand("ingest", "(not available in this build)");
    sub->callback([] { throw Error("'davn ingest' is not available in this build"); });
}

} // namespace davn::cli
