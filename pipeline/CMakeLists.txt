# SPDX-License-Identifier: MIT
# Wires the stages together: ingest of a run into a trace, replay into a
# dataset, the replay config, validation and sweeps.
add_library(davn_pipeline STATIC
  config.cpp
  env.cpp
  vector_env.cpp
  ingest.cpp
  isolated.cpp
  replay.cpp
  scenario.cpp
  score.cpp
  score_table.cpp
  statistics.cpp
  benchmark.cpp
  steps.cpp
  traffic.cpp
  trajectories.cpp
  plan.cpp
  slurm.cpp
  sweep.cpp
  validate.cpp)
target_include_directories(davn_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_pipeline
  PUBLIC davn_formats davn_traffic davn_ingest davn_models davn_common nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus Boost::headers)
