// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "formats/isolated.hpp"
#include "pipeline/validate.hpp"

#include <fmt/format.h>

#include <memory>

namespace davn::cli {

namespace {

struct ValidateArgs {
    std::string file;
    bool quick = false;
};

} // namespace

void add_validate(CLI::App& app) {
    auto a = std::make_shared<ValidateArgs>();
    auto* sub = app.add_subcommand("validate", "check a trace or dataset against the layout it declares and prove its content");
    sub->add_option("FILE", a->file, "trace (.h5) or dataset (.h5)")->required();
    sub->add_flag("--quick", a->quick,
                  "check the structure only: layout, dtypes, shapes and attributes, without reading the data");
    sub->footer("Lists every violation, recomputes the canonical content hash (all datasets and attributes\n"
                "except build provenance) and compares it with the one stored when the file was written.\n"
                "Exit 1 if the file violates its layout or its content changed.");
    sub->callback([a] {
        // The file is read in a child process: damaged HDF5 metadata can crash the library.
        const auto text = formats::read_isolated(a->file, [a] {
            const auto report = pipeline::validate_file(a->file, a->quick);
            std::string out;
            for (const auto& v : report.violations) {
                out += fmt::format("{}: {}: {}\n", a->file, v.where, v.what);
            }
            if (!report.content_hash.empty()) {
                out += fmt::format("content_hash {}\n", report.content_hash);
            }
            if (!report.violations.empty()) {
                // The listing first, then the error: the child's stdout is the parent's.
                fmt::print("{}", out);
                throw Error(fmt::format("{} does not conform to {}: {} violation{}", a->file,
                                        report.schema_version.empty() ? "any known layout" : report.schema_version,
                                        report.violations.size(), report.violations.size() == 1 ? "" : "s"));
            }
            return out + fmt::format("{}: ok ({}{})\n", a->file, report.schema_version, a->quick ? ", structure only" : "");
        });
        fmt::print("{}", text);
    });
}

} // namespace davn::cli
