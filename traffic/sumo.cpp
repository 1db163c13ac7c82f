// SPDX-License-Identifier: MIT
#include "traffic/sumo.hpp"

#include "common/error.hpp"
#include "common/process.hpp"
#include "common/text.hpp"

#include <fmt/format.h>

namespace davn::traffic {

namespace fs = std::filesystem;

namespace {

fs::path require(const char* name, const char* env) {
    auto p = find_program(name, env);
    if (p.empty()) {
        throw Error(fmt::format("cannot find '{}' (or the program named by {}); install it with "
                                "'apt-get install sumo sumo-tools' or 'make deps'",
                                name, env));
    }
    return p;
}

} // namespace

fs::path require_sumo() { return require("sumo", "DAVN_SUMO"); }
fs::path require_netconvert() { return require("netconvert", "DAVN_NETCONVERT"); }

std::string program_version(const fs::path& program) {
    Command c;
    c.program = program;
    c.args = {"--version"};
    c.cwd = fs::temp_directory_path();
    const auto out = capture(c);
    if (!out.status.ok() || out.output.empty()) {
        return "unknown";
    }
    return trim(split_lines(out.output).front());
}

std::string sumo_version() { return program_version(require_sumo()); }

} // namespace davn::traffic
