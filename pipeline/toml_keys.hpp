// SPDX-License-Identifier: MIT
#pragma once

// Places and keys of the TOML files davn reads beside its configs (sweep
// files, benchmark tasks): "file:line:column", and the one check of a
// table's keys against those it allows.

#include "common/error.hpp"
#include "common/text.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace davn::pipeline {

inline std::string toml_place(const std::filesystem::path& file, const toml::source_region& r) {
    return file_place(file.string(), r.begin.line, r.begin.column);
}

// davn::Error "unknown KIND key 'PREFIXKEY' at PLACE; did you mean ..." for
// a key of `t` not in `allowed` (KIND: "sweep", "task").
inline void check_toml_keys(const toml::table& t, const std::vector<std::string>& allowed, const std::string& prefix,
                            const std::filesystem::path& file, std::string_view kind) {
    for (const auto& [k, v] : t) {
        if (std::find(allowed.begin(), allowed.end(), k.str()) != allowed.end()) continue;
        std::vector<std::string> keys;
        for (const auto& a : allowed) keys.push_back(prefix + a);
        throw Error(fmt::format("unknown {} key '{}{}' at {}{}", kind, prefix, k.str(), toml_place(file, k.source()),
                                did_you_mean(prefix + std::string(k.str()), keys)));
    }
}

} // namespace davn::pipeline
