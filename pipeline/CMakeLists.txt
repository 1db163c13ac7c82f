# SPDX-License-Identifier: MIT
# Wires the stages together: traffic runs, trace files, replay, datasets,
# sweeps. The only library that includes HDF5 (in h5.cpp alone).
add_library(davn_pipeline STATIC
  config.cpp
  dataset.cpp
  h5.cpp
  replay.cpp
  schema.cpp
  sweep.cpp
  trace_dump.cpp
  trace_file.cpp
  trace_ingest.cpp
  validate.cpp
)
target_include_directories(davn_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(davn_pipeline PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(davn_pipeline PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(davn_pipeline
  PUBLIC davn_traffic davn_ingest davn_models davn_schemas davn_common
  PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES}
          nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
