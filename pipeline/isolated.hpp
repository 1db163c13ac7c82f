// SPDX-License-Identifier: MIT
#pragma once

// What the forked children that read HDF5 files (formats::read_isolated)
// hand back: a JSON object with named fields, not text to parse again. The
// parent reads it with errors that name the file the child read.

#include "common/error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>

namespace davn::pipeline {

// Runs `work` in a child reading `file` and returns the object it
// returned. Errors of `work` are thrown again as read_isolated does; a
// reply that is not a JSON object is davn::Error naming `file`.
nlohmann::json read_isolated_json(const std::filesystem::path& file, const std::function<nlohmann::json()>& work);

// Field `name` of such a result as a T; davn::Error naming `file` and the
// field when it is missing or holds another type.
template <class T>
T result_field(const nlohmann::json& result, const char* name, const std::filesystem::path& file) {
    try {
        return result.at(name).get<T>();
    } catch (const nlohmann::json::exception& e) {
        throw Error(fmt::format("cannot take '{}' from the reader of '{}': {}", name, file.string(), e.what()));
    }
}

} // namespace davn::pipeline
