# SPDX-License-Identifier: MIT
# Archival releases: BagIt bags of a sweep's datasets with what made them,
# their metadata, and their verification and regeneration.
add_library(davn_release STATIC
  archive.cpp
  bag.cpp
  croissant.cpp
  describe.cpp
  metadata.cpp
  release.cpp
  verify.cpp)
target_include_directories(davn_release PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_release
  PUBLIC davn_pipeline davn_common nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)
