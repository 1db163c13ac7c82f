// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace davn::test {

struct RunResult {
    int status = -1;  // exit status, or 128 + signal number
    std::string out;
    std::string err;
};

// Runs `program args...` with stdin closed, capturing stdout and stderr.
RunResult run(const std::string& program, const std::vector<std::string>& args,
              const std::vector<std::string>& extra_env = {});

// Runs the davn binary of this build.
RunResult run_davn(const std::vector<std::string>& args,
                   const std::vector<std::string>& extra_env = {});

// A fresh empty folder under the system temp dir, removed on destruction.
class TempDir {
public:
    explicit TempDir(const std::string& tag = "davn-test");
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const noexcept { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

private:
    std::filesystem::path m_path;
};

std::filesystem::path source_dir();  // the davn source tree
std::filesystem::path davn_binary(); // the davn of this build
std::string read_file(const std::filesystem::path& path);
void write_file(const std::filesystem::path& path, const std::string& text);
// The bytes a gzip file (every member) holds, as zcat gives them.
std::string gunzip(const std::string& gz);

// A sweep file of one 20 s SUMO run (10 veh/km, seed 3) replayed with the
// report's config over `grid` (the lines of its [replay.grid]).
std::string short_sweep_text(const std::string& grid);

} // namespace davn::test
