// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace davn {

// Anything about a file or what it holds (missing, unreadable, damaged,
// invalid: a config or sweep file's unknown key or bad value too), or a
// failed run: exit status 1. The message names the place ("cannot parse
// attribute 'speed' of vehicle 'v12' at fcd.xml:1043:17").
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A wrong command line (an unknown flag, a missing or bad argument, a bad
// --set key=value): exit status 2.
class UsageError : public Error {
public:
    using Error::Error;
};

// Exit status for an exception caught in main.
int exit_code_for(const std::exception& e) noexcept;

} // namespace davn
