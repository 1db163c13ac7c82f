// SPDX-License-Identifier: MIT
#pragma once

// Reading a file in a child process, so that HDF5 crashing on a damaged
// file ends with an error naming it instead of ending davn.

#include <filesystem>
#include <functional>
#include <string>

namespace davn::formats {

// Runs `work`, which reads `file`, in a forked child (common/process.hpp,
// run_forked) and returns what it returns. HDF5 can crash on damaged
// metadata; a child that ends without returning is davn::Error naming the
// file and how the reader ended. An exception of `work` is thrown here again
// with its message (as davn::UsageError when it was one).
std::string read_isolated(const std::filesystem::path& file, const std::function<std::string()>& work);

} // namespace davn::formats
