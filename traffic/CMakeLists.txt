# SPDX-License-Identifier: MIT
# The traffic stage: SUMO runs of the ring scenario, their routes, the run
# check and the manifest.
add_library(davn_traffic STATIC
  scenario.cpp
  routes.cpp
  sumo.cpp
  run.cpp
  fcd_stream.cpp
  manifest.cpp)
target_include_directories(davn_traffic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_traffic
  PUBLIC davn_ingest davn_common nlohmann_json::nlohmann_json)
