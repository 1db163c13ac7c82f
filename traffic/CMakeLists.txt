# SPDX-License-Identifier: MIT
# The traffic stage: scenarios (a folder of SUMO inputs and its
# scenario.toml), SUMO runs of them, their parameters, the demand davn
# makes, the run check and the manifest. It reads SUMO's files through
# RunReader (run.hpp), which pipeline/ gives it: traffic/ needs common/ only.
add_library(davn_traffic STATIC
  parameters.cpp
  scenario.cpp
  routes.cpp
  demand.cpp
  sumo.cpp
  run.cpp
  manifest.cpp)
target_include_directories(davn_traffic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_traffic
  PUBLIC davn_common nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)
