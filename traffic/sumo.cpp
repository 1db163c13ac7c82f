// SPDX-License-Identifier: MIT
#include "traffic/sumo.hpp"

#include "common/error.hpp"
#include "common/process.hpp"
#include "common/text.hpp"

#include <fmt/format.h>

#include <cstdlib>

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

fs::path sumo_home() {
    std::error_code ec;
    if (const char* home = std::getenv("SUMO_HOME"); home != nullptr && *home != '\0') {
        if (!fs::is_directory(home, ec)) throw Error(fmt::format("cannot use SUMO_HOME='{}': no such folder", home));
        return home;
    }
    if (fs::is_directory("/usr/share/sumo", ec)) return "/usr/share/sumo";
    throw Error("cannot find SUMO's data folder (SUMO_HOME, or /usr/share/sumo); install it with 'apt-get install "
                "sumo sumo-tools' or 'make deps', or set SUMO_HOME");
}

fs::path require_random_trips() {
    std::error_code ec;
    if (const char* given = std::getenv("DAVN_RANDOM_TRIPS"); given != nullptr && *given != '\0') {
        if (!fs::is_regular_file(given, ec))
            throw Error(fmt::format("cannot use DAVN_RANDOM_TRIPS='{}': no such file", given));
        return given;
    }
    const auto script = sumo_home() / "tools" / "randomTrips.py";
    if (!fs::is_regular_file(script, ec)) {
        throw Error(fmt::format("cannot find SUMO's randomTrips.py ('{}'), which makes the trips of demand by rate; "
                                "install it with 'apt-get install sumo-tools' or 'make deps', or name a copy with "
                                "DAVN_RANDOM_TRIPS",
                                script.string()));
    }
    return script;
}

fs::path require_python() { return require("python3", "DAVN_PYTHON"); }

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

Environment frozen_clock_env() {
    fs::path lib;
    std::error_code ec;
    if (const char* given = std::getenv("DAVN_FAKETIME_LIB"); given != nullptr && *given != '\0') {
        lib = given;
        if (!fs::is_regular_file(lib, ec)) {
            throw Error(fmt::format("cannot use DAVN_FAKETIME_LIB='{}': no such file", given));
        }
    } else {
        // Debian's libfaketime, under the multiarch folder of this machine.
        for (const auto& e : fs::directory_iterator("/usr/lib", ec)) {
            const auto candidate = e.path() / "faketime" / "libfaketime.so.1";
            if (fs::is_regular_file(candidate, ec)) {
                lib = candidate;
                break;
            }
        }
        if (lib.empty()) {
            throw Error("cannot find libfaketime (/usr/lib/*/faketime/libfaketime.so.1), which davn traffic runs "
                        "SUMO under for reproducible outputs; install it with 'apt-get install libfaketime' or "
                        "'make deps', or name a copy with DAVN_FAKETIME_LIB");
        }
    }
    std::string preload = lib.string();
    if (const char* other = std::getenv("LD_PRELOAD"); other != nullptr && *other != '\0') {
        preload += std::string(" ") + other;
    }
    return {{"LD_PRELOAD", preload},
            {"FAKETIME", frozen_clock},  // no '@' or offset: the clock stands still
            {"FAKETIME_DONT_FAKE_MONOTONIC", "1"},
            {"TZ", "UTC"}};
}

} // namespace davn::traffic
