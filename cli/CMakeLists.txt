# SPDX-License-Identifier: MIT
# The davn executable: one source file per subcommand.
add_executable(davn
  main.cpp
  traffic.cpp
  ingest.cpp
  replay.cpp
  validate.cpp
  inspect.cpp
  sweep.cpp
  trajectories.cpp
  score.cpp
  benchmark.cpp
  release.cpp
  verify.cpp)
target_link_libraries(davn PRIVATE davn_release davn_pipeline davn_common CLI11::CLI11 nlohmann_json::nlohmann_json davn_flags)
set_target_properties(davn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS davn RUNTIME DESTINATION bin)
