// SPDX-License-Identifier: MIT
#include "cli/isolated.hpp"

#include "common/error.hpp"
#include "common/log.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <sys/wait.h>
#include <unistd.h>

namespace davn::cli {

void run_isolated(const std::filesystem::path& file, const std::function<void()>& work) {
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        throw Error(fmt::format("cannot start a process to read '{}': {}", file.string(), std::strerror(errno)));
    }
    if (pid == 0) {
        int code = 0;
        try {
            work();
        } catch (const std::exception& e) {
            log_line(fmt::format("davn: error: {}", e.what()));
            code = exit_code_for(e);
        }
        std::fflush(stdout);
        std::fflush(stderr);
        ::_exit(code);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            throw Error(fmt::format("cannot wait for the reader of '{}': {}", file.string(), std::strerror(errno)));
        }
    }
    if (WIFSIGNALED(status)) {
        throw Error(fmt::format("cannot read '{}': its HDF5 structure is corrupt (the HDF5 library stopped with "
                                "signal {}, {})",
                                file.string(), WTERMSIG(status), strsignal(WTERMSIG(status))));
    }
    if (WEXITSTATUS(status) != 0) {
        throw AlreadyReported(WEXITSTATUS(status));  // the child has said why
    }
}

} // namespace davn::cli
