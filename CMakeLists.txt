# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(davn VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "UAV placement datasets from recorded highway traffic")

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are linked into the Python module (python/) as well.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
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
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's t quantile
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)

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
add_subdirectory(python)
add_subdirectory(bench)
if(DAVN_FUZZ)
  add_subdirectory(fuzz)
endif()

# davn's data folder, found by common/data.cpp beside the binary. In the
# build tree share/davn links to the sources, so an edit needs no
# re-configure.
set(DAVN_BUILD_DATA ${PROJECT_BINARY_DIR}/share/davn)
file(MAKE_DIRECTORY ${DAVN_BUILD_DATA})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data/scenarios ${DAVN_BUILD_DATA}/scenarios SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data/configs ${DAVN_BUILD_DATA}/configs SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/schemas ${DAVN_BUILD_DATA}/schemas SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/workflow ${DAVN_BUILD_DATA}/workflow SYMBOLIC)

# Installed: PREFIX/bin/davn (cli/) and copies in PREFIX/share/davn. The
# paths are fixed, not GNUInstallDirs', since data_dir() looks exactly there.
# Installing (and cpack, through CMake's preinstall) takes the build as it
# stands: a build started by a package test would relink davn under the
# tests running beside it. `make install` and `make package` build first.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
install(DIRECTORY data/scenarios data/configs data/benchmarks DESTINATION share/davn)
install(DIRECTORY schemas DESTINATION share/davn
        FILES_MATCHING PATTERN "*.json" PATTERN "*.md")
install(DIRECTORY workflow DESTINATION share/davn USE_SOURCE_PERMISSIONS
        PATTERN ".*" EXCLUDE PATTERN "__pycache__" EXCLUDE)
install(FILES README.md DESTINATION share/doc/davn)
install(FILES LICENSE DESTINATION share/doc/davn OPTIONAL)
install(DIRECTORY docs DESTINATION share/doc/davn FILES_MATCHING PATTERN "*.md")

# `make package`: a Debian package of the installed files under /usr.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME davn)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION [[
davn runs SUMO on a ring highway, stores the traffic as HDF5 traces and
replays UAV channel, queue, energy and safety models over them into
versioned, checksummed HDF5 datasets for drone placement.]])
set(DAVN_MAINTAINER "davn maintainers <maintainers@davn.invalid>" CACHE STRING
    "The Maintainer field of the Debian package")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${DAVN_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The libraries come from dpkg-shlibdeps; SUMO is run (under libfaketime's
# frozen clock), not linked.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "sumo, libfaketime")
# SUMO's XML schemas, for SUMO_HOME=/usr/share/sumo; what the Python package imports.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "sumo-tools, python3-numpy, python3-h5py, python3-xarray")
include(CPack)

if(DAVN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
