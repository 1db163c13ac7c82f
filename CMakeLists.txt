# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(davn VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "UAV placement datasets from recorded highway traffic")

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DAVN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DAVN_TESTS "Build the tests" ON)
option(DAVN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(HDF5 REQUIRED COMPONENTS C CXX HL)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Flags every davn target shares: C++20, warnings, and reproducible numerics
# (no contraction into FMA, so results do not depend on the compiler's choice).
add_library(davn_flags INTERFACE)
target_compile_features(davn_flags INTERFACE cxx_std_20)
target_compile_options(davn_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -ffp-contract=off -fno-fast-math)
if(DAVN_SANITIZE)
  target_compile_options(davn_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(davn_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(common)
add_subdirectory(schemas)
add_subdirectory(ingest)
add_subdirectory(models)
add_subdirectory(traffic)
add_subdirectory(formats)
add_subdirectory(pipeline)
add_subdirectory(release)
add_subdirectory(cli)
add_subdirectory(bench)
if(DAVN_FUZZ)
  add_subdirectory(fuzz)
endif()

if(DAVN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
