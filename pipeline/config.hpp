// SPDX-License-Identifier: MIT
#pragma once

// The replay configuration: every model parameter (models::Params) plus the
// dataset seed, read from TOML. Keys are the Params member paths
// ("channel.eta_los_db"); `seed` is top level. Without a file the defaults
// are the report's values, identical to data/configs/report.toml.

#include "models/params.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace davn::pipeline {

struct Config {
    models::Params params;
    std::uint64_t seed = 1;  // dataset seed (D7)
    // Where a key was last set: messages name the place of the key a user
    // gave, and its exit status follows the place (a command line's is 2, a
    // file's 1).
    struct Setting {
        std::string key;
        std::string place;         // "t.toml:3:11", "--set uav.range_m=400"
        bool command_line = false; // --set or --trajectories, not a file
        bool one_value = false;    // a per-UAV list given as one value, every UAV's
    };
    // Each key the user set, in the order set. Not part of the config's content.
    std::vector<Setting> set_at;
};

// Reads a TOML file over the defaults and validates it. Unknown keys, keys
// of the traffic stage, values of the wrong type and invalid values are
// davn::Error naming the key, the file, line and column, and the nearest
// known key or word.
Config load_config(const std::filesystem::path& path);
Config parse_config(std::string_view toml_text, std::string_view source_name);

// Reads TOML over `config`, as parse_config does over the defaults, but
// validates nothing (the config is a layer of another, pipeline/scenario.hpp).
void apply_config_text(Config& config, std::string_view toml_text, std::string_view source_name);

// `base` with every key `top` set (Config::set_at) taken from `top`, value
// and place, in the order `top` set them, and `top`'s seed: a config layered
// over another (D31). Keys `top` did not set keep `base`'s values and places.
Config overlay(Config base, const Config& top);

// Where `key` was last set, or nullptr when it has its default value.
const Config::Setting* find_setting(const Config& config, std::string_view key);

// Applies one "key=value" override; the value is TOML ("1.5", "[1, 2]",
// "\"all\"") or a bare word taken as a string ("nonpreemptive"). Checks the
// key and the value's type (davn::UsageError naming "--set key=value");
// validate() checks the whole once every override is applied.
void apply_override(Config& config, std::string_view assignment);
// Applies a parsed value to one key, set at `source` (a sweep's grid, whose
// values come from its file): errors are davn::Error naming `source`.
void apply_value_text(Config& config, std::string_view key, std::string_view toml_value, std::string_view source);

// Validates the model parameters (models::validate). A rule over two keys
// blames the one the user set last, with the place it was set.
void validate(const Config& config);

// An error about `key` as the config tells it: "HEAD at PLACE: RULE" with
// the place the key was last set (or "HEAD: RULE" at its default), as
// davn::UsageError when that was the command line, else davn::Error.
[[noreturn]] void config_error(const Config& config, std::string_view key, std::string_view head,
                               std::string_view rule);

// D28: the UAVs fly the positions of a trajectory file. trajectory.policy
// becomes "file", set at "--trajectories FILE"; record_trajectory_file
// adds the file's name, sha256 and number of UAVs (uav.count) once it is
// read. An error when the config sets another count, or names another
// file by its sha256.
void fly_trajectory_file(Config& config, std::string_view file);
void record_trajectory_file(Config& config, std::string_view name, std::string_view sha256, std::size_t uavs);

// Where a traffic parameter given as a replay key belongs ("'davn traffic
// --density' or a sweep's [traffic] densities"), or nothing when `key` is
// none: "traffic.density", "traffic.densities", the former
// "scenario.aggressive_share", ... Replay configs refuse them with it.
std::optional<std::string> traffic_parameter_home(std::string_view key);

// Every key in its stable order (the order of normalised text).
std::vector<std::string> config_keys();
// The value of one key as TOML text ("0.28", "[5.0, 10.0]", "\"all\""),
// or "" for a key the config does not have (apply_value_text names it).
std::string value_text(const Config& config, std::string_view key);

// The normalised effective configuration: every key that applies with its
// value, tables in a fixed order, no comments. Equal configs give equal
// text. Per-UAV lists are written in full, uav.count entries each; with
// trajectory.policy "file" the keys of the seeded policies (uav.speeds_kmh
// and the rest of [trajectory]) are left out, since no UAV flew them, and
// trajectory.file and file_sha256 name the file (they apply to it alone).
std::string normalised_text(const Config& config);

// normalised_text of the keys the config set (Config::set_at) and its seed
// alone: a config to layer over a trace's scenario (pipeline/scenario.hpp),
// as a sweep writes its replays' configs. Keys at their defaults are left
// for the scenario and its road to give.
std::string set_keys_text(const Config& config);

} // namespace davn::pipeline
