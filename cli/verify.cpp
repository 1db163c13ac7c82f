// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/process.hpp"
#include "common/log.hpp"
#include "release/verify.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>

namespace davn::cli {

namespace {

struct VerifyArgs {
    std::string bag;
    std::string regenerate;
    unsigned jobs = 1;
    bool allow_other_sumo = false, quiet = false;
};

} // namespace

void add_verify(CLI::App& app) {
    auto a = std::make_shared<VerifyArgs>();
    auto* sub = app.add_subcommand("verify", "check a release made by 'davn release', and optionally regenerate it");
    sub->add_option("BAG", a->bag, "the release's folder")->required();
    // A flag whose value, if any, follows '=': `--regenerate BAG` keeps BAG.
    sub->add_flag("--regenerate{traces}", a->regenerate,
                  "also replay every dataset from its stored trace and config (--regenerate or "
                  "--regenerate=traces), or rerun SUMO, ingest and replay (--regenerate=scratch)")
        ->check(CLI::IsMember({"traces", "scratch"}));
    sub->add_option("-j,--jobs", a->jobs, "regeneration jobs at once (default 1)")->check(CLI::Range(1u, 256u));
    sub->add_flag("--allow-other-sumo", a->allow_other_sumo,
                  "regenerate from scratch even when this machine's SUMO is another version");
    sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
    sub->footer("Prints one line per file or check: ok, MISMATCH, MISSING or EXTRA, then a summary; exit\n"
                "status 1 on any failure. A replay by the same davn build must give the same bytes, another\n"
                "build the same content hash.");
    sub->callback([a, sub] {
        release::VerifyOptions o;
        o.bag = a->bag;
        if (sub->count("--regenerate") > 0) {
            o.regenerate = a->regenerate == "scratch" ? release::Regenerate::scratch : release::Regenerate::traces;
        }
        o.jobs = a->jobs;
        o.allow_other_sumo = a->allow_other_sumo;
        o.davn_binary = this_program();
        o.progress = !a->quiet;
        const auto r = release::verify(o, [](const release::Finding& f) {
            fmt::print("{:<9}{}{}\n", f.status, f.what, f.detail.empty() ? "" : ": " + f.detail);
            std::fflush(stdout);
        });
        std::map<std::string, std::size_t> count;
        for (const auto& f : r.findings) ++count[f.status];
        std::string summary;
        for (const auto& [s, n] : count) summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", n, s);
        if (!r.ok()) {
            throw Error(fmt::format("verify: {} does not check: {}", a->bag, summary));
        }
        log("verify: {} checks: {}", a->bag, summary);
    });
}

} // namespace davn::cli
