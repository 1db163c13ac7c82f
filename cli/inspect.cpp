// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "formats/dump.hpp"
#include "formats/isolated.hpp"

#include <fmt/format.h>

#include <memory>

namespace davn::cli {

void add_inspect(CLI::App& app) {
    auto file = std::make_shared<std::string>();
    auto* sub = app.add_subcommand("inspect", "summarise a trace or dataset: dimensions, provenance, feature ranges");
    sub->add_option("FILE", *file, "trace or dataset (.h5)")->required();
    sub->callback([file] { fmt::print("{}", formats::read_isolated(*file, [file] { return formats::inspect_text(*file); })); });
}

} // namespace davn::cli
