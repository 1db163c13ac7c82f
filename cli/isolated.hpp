// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <functional>

namespace davn::cli {

// Runs `work` on `file` in a child process. The HDF5 library can abort on
// corrupted metadata rather than report an error; in a child that becomes
// a davn::Error naming the file instead of a crash of davn. Exceptions of
// `work` keep their meaning (the child's exit code is passed on).
void run_isolated(const std::filesystem::path& file, const std::function<void()>& work);

} // namespace davn::cli
