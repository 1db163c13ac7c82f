// SPDX-License-Identifier: MIT
#pragma once

#include "common/files.hpp"
#include "pipeline/config.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

// Each subcommand lives in its own file and registers itself on the app.
// The callback it installs does the work; errors leave it as exceptions
// (davn::Error -> exit 1, davn::UsageError -> exit 2), caught once in main.
namespace davn::cli {

void add_traffic(CLI::App& app);
void add_ingest(CLI::App& app);
void add_replay(CLI::App& app);
void add_validate(CLI::App& app);
void add_inspect(CLI::App& app);
void add_sweep(CLI::App& app);
void add_trajectories(CLI::App& app);
void add_score(CLI::App& app);
void add_benchmark(CLI::App& app);
void add_release(CLI::App& app);
void add_verify(CLI::App& app);

// The user's config of replay and trajectories: the file (or the built-in
// defaults), then each --set in order, then --seed, then a trajectory
// file's policy "file" (replay's --trajectories). Not validated here: the
// command validates it over the trace's scenario (pipeline/scenario.hpp).
pipeline::Config effective_config(const std::string& file, const std::vector<std::string>& sets,
                                  std::optional<std::uint64_t> seed, const std::string& trajectories = {});

// For a flag that keeps an existing output (a sweep's store names its
// outputs by what they come from, and several writers may meet there):
// takes the output's lock into `lock` (waiting while another writer makes
// it), then true when `path` exists and `check` accepts it, logged as
// "KEEPING 'PATH'", with ": another writer made it" when it waited for one
// or `others_make_it` (a sweep starts such a job only while its output is
// missing); false with the lock held, for this command to make it.
// `check` throws davn::Error for an output that is not this job's or is
// damaged. `flag` and --force contradict each other.
bool keep_existing(const std::string& path, bool force, const char* flag, const char* keeping,
                   std::optional<OutputLock>& lock, const std::function<void(const std::string&)>& check,
                   bool others_make_it = false);
// The check of a trace or dataset that keep_existing keeps: its layout and
// structure (davn validate --quick), read in a child process.
void check_h5_output(const std::string& path);

} // namespace davn::cli
