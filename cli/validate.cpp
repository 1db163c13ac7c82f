// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "cli/isolated.hpp"
#include "common/error.hpp"
#include "pipeline/validate.hpp"

#include <fmt/format.h>

#include <memory>

namespace davn::cli {

void add_validate(CLI::App& app) {
    auto file = std::make_shared<std::string>();
    auto* sub = app.add_subcommand("validate", "check a trace or dataset against the layout it declares");
    sub->add_option("FILE", *file, "trace (.h5) or dataset (.h5)")->required();
    sub->footer("Lists every violation and prints the canonical content hash (all datasets and attributes\n"
                "except build provenance). Exit 1 if the file violates its layout.");
    auto validate = [file] {
        const auto report = pipeline::validate_file(*file);
        for (const auto& v : report.violations) {
            fmt::print("{}: {}: {}\n", *file, v.where, v.what);
        }
        if (!report.content_hash.empty()) {
            fmt::print("content_hash {}\n", report.content_hash);
        }
        if (!report.violations.empty()) {
            throw Error(fmt::format("{} does not conform to {}: {} violation{}", *file,
                                    report.schema_version.empty() ? "any known layout" : report.schema_version,
                                    report.violations.size(), report.violations.size() == 1 ? "" : "s"));
        }
        fmt::print("{}: ok ({})\n", *file, report.schema_version);
    };
    sub->callback([file, validate] { run_isolated(*file, validate); });
}

} // namespace davn::cli
