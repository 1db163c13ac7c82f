# SPDX-License-Identifier: MIT
set(DAVN_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
# Re-read the commit at every build (a stale one would be false provenance).
add_custom_target(davn_version_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in
          -DOUT=${DAVN_VERSION_CPP} -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${DAVN_VERSION_CPP}
  COMMENT "Recording the source commit"
  VERBATIM)
add_library(davn_common STATIC
  error.cpp
  data.cpp
  sha256.cpp
  files.cpp
  log.cpp
  process.cpp
  text.cpp
  ${DAVN_VERSION_CPP})
add_dependencies(davn_common davn_version_stamp)
target_include_directories(davn_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_common PUBLIC davn_flags fmt::fmt PRIVATE OpenSSL::Crypto)
