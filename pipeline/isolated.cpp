// SPDX-License-Identifier: MIT
#include "pipeline/isolated.hpp"

#include "common/text.hpp"
#include "formats/isolated.hpp"

namespace davn::pipeline {

nlohmann::json read_isolated_json(const std::filesystem::path& file, const std::function<nlohmann::json()>& work) {
    const auto text = formats::read_isolated(file, [&] { return work().dump(); });
    nlohmann::json result;
    try {
        result = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw Error(fmt::format("cannot read what the reader of '{}' returned: {}", file.string(), lower_first(e.what())));
    }
    if (!result.is_object()) {
        throw Error(fmt::format("cannot read what the reader of '{}' returned: not a JSON object", file.string()));
    }
    return result;
}

} // namespace davn::pipeline
