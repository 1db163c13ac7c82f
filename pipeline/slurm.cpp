// SPDX-License-Identifier: MIT
#include "pipeline/slurm.hpp"

#include "common/files.hpp"

#include <fmt/format.h>

#include <map>
#include <string>

namespace davn::pipeline {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& word) {
    std::string out = "'";
    for (char c : word) {
        if (c == '\'') out.append("'\\''");
        else out.push_back(c);
    }
    out.push_back('\'');
    return out;
}

// One job as a shell line: skipped when its output exists, its log kept.
std::string job_line(const SweepJob& j) {
    std::string command = "\"$DAVN\"";
    for (const auto& a : j.args) {
        command.push_back(' ');
        command.append(quoted(a));
    }
    return fmt::format("{{ [ -e {0} ] || {1} > {2} 2>&1; }}", quoted(j.done_marker().string()), command,
                       quoted(j.log().string()));
}

std::string join(const std::vector<std::string>& lines, const char* between) {
    std::string out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i > 0) out.append(between);
        out.append(lines[i]);
    }
    return out;
}

// An array script: task T of chunk C runs line C * SIZE + T + 1 of TASKS.
std::string array_script(const std::string& name, const std::string& stage, const std::string& tasks,
                         unsigned size) {
    return fmt::format(R"(#!/bin/sh
# {0}: the {1} of one (density, seed) chain per array task. Written by
# `davn sweep --plan --slurm-array`; submit with slurm/submit.sh.
#SBATCH --job-name=davn-{0}-{1}
#SBATCH --output=logs/slurm-{1}-%A_%a.out
set -eu
line=$((DAVN_CHUNK * {3} + SLURM_ARRAY_TASK_ID + 1))
task=$(sed -n "${{line}}p" {2})
[ -n "$task" ] || {{ echo "no task at line $line of {2}" >&2; exit 1; }}
eval "$task"
)",
                       name, stage, tasks, size);
}

} // namespace

std::vector<fs::path> write_slurm_arrays(const fs::path& output_dir, const SweepPlan& plan, const fs::path& davn,
                                         unsigned max_array) {
    // The chains in plan order; each job joins its group's line.
    std::vector<std::string> groups;
    std::map<std::string, std::pair<std::vector<std::string>, std::vector<std::string>>> lines;
    for (const auto& j : plan.jobs) {
        auto [it, fresh] = lines.try_emplace(j.group);
        if (fresh) groups.push_back(j.group);
        (j.kind == "replay" ? it->second.second : it->second.first).push_back(job_line(j));
    }
    std::string traffic, replay;
    for (const auto& g : groups) {
        traffic += join(lines[g].first, " && ") + "\n";
        // Every replay of the chain runs even when one fails; the task fails then.
        replay += "rc=0; " + join(lines[g].second, " || rc=1; ") + (lines[g].second.empty() ? "" : " || rc=1; ") +
                  "exit $rc\n";
    }
    const auto chunks = (groups.size() + max_array - 1) / max_array;
    std::string submit = fmt::format(R"(#!/bin/sh
# Submits sweep {0} as Slurm job arrays: {1} chains in {2} chunk(s) of at most
# {3} tasks. Options such as the partition, account or time limit come from
# sbatch's input variables (SBATCH_PARTITION, SBATCH_ACCOUNT, SBATCH_TIMELIMIT).
# DAVN names the program the tasks run (default: the one that planned).
set -eu
cd "$(dirname "$0")/.."
out=$(pwd)
DAVN=${{DAVN:-{4}}}
export DAVN
replays=""
submit() {{ id=$(sbatch --parsable --chdir="$out" --export=ALL "$@") || exit 1; echo "${{id%%;*}}"; }}
)",
                                     plan.name, groups.size(), chunks, max_array, quoted(davn.string()));
    for (std::size_t c = 0; c < chunks; ++c) {
        const auto first = c * max_array;
        const auto count = std::min<std::size_t>(max_array, groups.size() - first);
        submit += fmt::format(
            "t=$(DAVN_CHUNK={0} submit --array=0-{1} slurm/traffic.sbatch)\n"
            "r=$(DAVN_CHUNK={0} submit --array=0-{1} --dependency=aftercorr:$t --kill-on-invalid-dep=yes "
            "slurm/replay.sbatch)\n"
            "replays=\"$replays:$r\"\n"
            "echo \"chunk {0}: traffic $t, replays $r\"\n",
            c, count - 1);
    }
    // afterany: the index runs when every replay task ended and names what failed.
    submit += chunks == 0 ? "i=$(submit slurm/index.sbatch)\n"
                          : "i=$(submit --dependency=afterany$replays slurm/index.sbatch)\n";
    submit += "echo \"index $i\"\n";
    const std::string index = fmt::format(R"(#!/bin/sh
# {0}: index.json over the datasets present; exits 1 naming the jobs that
# are not done.
#SBATCH --job-name=davn-{0}-index
#SBATCH --output=logs/slurm-index-%j.out
set -eu
exec "$DAVN" sweep jobs.json --index
)",
                                          plan.name);

    const auto dir = output_dir / "slurm";
    fs::create_directories(dir);
    const std::vector<std::pair<std::string, std::string>> files{
        {"traffic.tasks", traffic},
        {"replay.tasks", replay},
        {"traffic.sbatch", array_script(plan.name, "traffic", "slurm/traffic.tasks", max_array)},
        {"replay.sbatch", array_script(plan.name, "replay", "slurm/replay.tasks", max_array)},
        {"index.sbatch", index},
        {"submit.sh", submit}};
    std::vector<fs::path> written;
    for (const auto& [name, text] : files) {
        write_file_atomically(dir / name, text);
        if (name.ends_with(".sh") || name.ends_with(".sbatch")) {
            fs::permissions(dir / name, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                            fs::perm_options::add);
        }
        written.push_back(dir / name);
    }
    return written;
}

} // namespace davn::pipeline
