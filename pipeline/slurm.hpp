// SPDX-License-Identifier: MIT
#pragma once

// A plan as Slurm job arrays, for sites without Snakemake: one array task
// per (density, seed) chain runs its traffic and ingest, a second array
// runs the chain's replays (task i after task i of the first, aftercorr),
// and a last job rebuilds the index. Arrays are cut into chunks of at most
// `max_array` tasks, under the cluster's MaxArraySize.

#include "pipeline/plan.hpp"

#include <filesystem>
#include <vector>

namespace davn::pipeline {

// Writes OUTPUT_DIR/slurm/ (task lists, sbatch scripts, submit.sh); returns
// the files written. Each task skips a job whose output exists, so a second
// submit.sh does only what is missing.
std::vector<std::filesystem::path> write_slurm_arrays(const std::filesystem::path& output_dir, const SweepPlan& plan,
                                                      const std::filesystem::path& davn, unsigned max_array);

} // namespace davn::pipeline
