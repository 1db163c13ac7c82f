// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/text.hpp"
#include "common/version.hpp"

#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

int main(int argc, char** argv) {
    // Past a file-size limit (ulimit -f) a write then fails with EFBIG, which
    // names the file, instead of the signal ending davn with nothing said.
    // Programs davn starts get the default back (common/process.cpp).
    std::signal(SIGXFSZ, SIG_IGN);

    CLI::App app{"davn: machine-learning datasets for UAV placement over a highway, "
                 "generated from recorded SUMO traffic traces"};
    app.name("davn");
    app.set_version_flag("--version",
                         fmt::format("davn {} (commit {})", davn::version(), davn::git_commit()));
    app.require_subcommand(1);

    davn::cli::add_traffic(app);
    davn::cli::add_ingest(app);
    davn::cli::add_replay(app);
    davn::cli::add_trajectories(app);
    davn::cli::add_score(app);
    davn::cli::add_benchmark(app);
    davn::cli::add_validate(app);
    davn::cli::add_inspect(app);
    davn::cli::add_sweep(app);
    davn::cli::add_release(app);
    davn::cli::add_verify(app);

    // CLI11 reports a mistyped subcommand as "a subcommand is required";
    // name the word instead.
    std::string sub;
    if (argc >= 2 && argv[1][0] != '-') {
        try {
            const auto* command = app.get_subcommand(argv[1]);
            sub = argv[1];
            // A command of commands (davn benchmark make): the same for its word.
            if (!command->get_subcommands({}).empty() && argc >= 3 && argv[2][0] != '-') {
                try {
                    command->get_subcommand(argv[2]);
                } catch (const CLI::OptionNotFound&) {
                    davn::log_line(fmt::format("davn: error: unknown subcommand '{} {}'; see 'davn {} --help'", sub,
                                               argv[2], sub));
                    return 2;
                }
            }
        } catch (const CLI::OptionNotFound&) {
            davn::log_line(fmt::format("davn: error: unknown subcommand '{}'; see 'davn --help'", argv[1]));
            return 2;
        }
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);  // --help, --version
    } catch (const CLI::ParseError& e) {
        // Every usage error in the one form; CLI11's own codes (105-115) are exit 2 to us.
        davn::log_line(fmt::format("davn: error: {}; see 'davn {}--help'", davn::lower_first(e.what()),
                                   sub.empty() ? "" : sub + " "));
        return 2;
    } catch (const std::exception& e) {
        davn::log_line(fmt::format("davn: error: {}", e.what()));
        // HDF5 1.10 crashes in its exit-time cleanup of a file whose writes
        // failed (a full disk). Every output is removed or kept by now, so
        // that cleanup has nothing left to do: skip it.
        std::fflush(nullptr);
        std::_Exit(davn::exit_code_for(e));
    }
    return 0;
}
