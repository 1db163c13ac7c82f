// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

// Each subcommand lives in its own file and registers itself on the app.
// The callback it installs does the work; errors leave it as exceptions
// (davn::Error -> exit 1, davn::UsageError -> exit 2), caught once in main.
namespace davn::cli {

void add_traffic(CLI::App& app);
void add_ingest(CLI::App& app);
void add_replay(CLI::App& app);
void add_validate(CLI::App& app);
void add_inspect(CLI::App& app);
void add_sweep(CLI::App& app);

} // namespace davn::cli
