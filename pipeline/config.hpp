// SPDX-License-Identifier: MIT
#pragma once

// The replay configuration: every model parameter (models::Params) plus the
// dataset seed, read from TOML. Keys are the Params member paths
// ("channel.eta_los_db"); `seed` is top level. Without a file the defaults
// are the report's values, identical to data/configs/report.toml.

#include "models/params.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace davn::pipeline {

struct Config {
    models::Params params;
    std::uint64_t seed = 1;  // dataset seed (D7)
    // Where each key was last set ("t.toml:3:11", "--set uav.range_m=400"),
    // in the order they were set: messages name the place of the key a user
    // gave. Not part of the config's content.
    std::vector<std::pair<std::string, std::string>> set_at;
};

// Reads a TOML file over the defaults and validates it. Unknown keys, keys
// of the traffic stage and values of the wrong type are davn::UsageError
// naming the key and the file.
Config load_config(const std::filesystem::path& path);
Config parse_config(std::string_view toml_text, std::string_view source_name);

// Applies one "key=value" override; the value is TOML ("1.5", "[1, 2]",
// "\"all\"") or a bare word taken as a string ("nonpreemptive"). Checks the
// key and the value's type; validate() checks the whole once every override
// is applied (so several per-UAV lists can change the UAV count together).
void apply_override(Config& config, std::string_view assignment);
// Applies a parsed value to one key (used by sweeps, whose values come from TOML).
void apply_value_text(Config& config, std::string_view key, std::string_view toml_value, std::string_view source);

// Validates the model parameters (models::validate). A rule over two keys
// blames the one the user set last, with the place it was set.
void validate(const Config& config);

// Every key in its stable order (the order of normalised text).
std::vector<std::string> config_keys();
// The value of one key as TOML text ("0.28", "[5.0, 10.0]", "\"all\"").
std::string value_text(const Config& config, std::string_view key);

// The normalised effective configuration: every key with its value, tables
// in a fixed order, no comments. Equal configs give equal text.
std::string normalised_text(const Config& config);

} // namespace davn::pipeline
