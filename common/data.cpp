// SPDX-License-Identifier: MIT
#include "common/data.hpp"

#include "common/error.hpp"
#include "common/process.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdlib>
#include <system_error>

namespace davn {

namespace fs = std::filesystem;

namespace {

// Every data folder holds the scenario: a folder without it is not one.
constexpr const char* marker = "scenarios/ring";

bool holds_data(const fs::path& dir) {
    std::error_code ec;
    return fs::is_directory(dir / marker, ec);
}

} // namespace

fs::path data_dir() {
    // An empty value counts as unset, as for other path variables.
    if (const char* env = std::getenv("DAVN_DATA_DIR"); env != nullptr && *env != '\0') {
        const fs::path dir = env;
        if (!holds_data(dir)) {
            throw Error(fmt::format("cannot use DAVN_DATA_DIR '{}': it holds no {}", dir.string(), marker));
        }
        return dir;
    }
    const fs::path exe = this_program();
    // /proc/self/exe has no symlinks left in it, so ".." can be taken lexically.
    const fs::path bin = exe.parent_path();
    const std::array<fs::path, 2> tried = {(bin / "../share/davn").lexically_normal(), bin / "share/davn"};
    for (const auto& dir : tried) {
        if (holds_data(dir)) {
            return dir;
        }
    }
    throw Error(fmt::format("cannot find davn's data ({}) in '{}' or '{}': "
                            "set DAVN_DATA_DIR to the folder that holds it",
                            marker, tried[0].string(), tried[1].string()));
}

} // namespace davn
