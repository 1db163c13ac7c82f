# SPDX-License-Identifier: MIT
configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(davn_common STATIC
  error.cpp
  sha256.cpp
  atomic_file.cpp
  log.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(davn_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_common PUBLIC davn_flags fmt::fmt PRIVATE OpenSSL::Crypto)
