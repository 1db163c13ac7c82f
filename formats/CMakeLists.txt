# SPDX-License-Identifier: MIT
# The file layouts: the HDF5 layer, the layout model read from schemas/*.json,
# and one reader and one writer per layout. The only library that includes
# HDF5 (in h5.cpp alone).
add_library(davn_formats STATIC
  h5.cpp
  hash.cpp
  repack.cpp
  layout.cpp
  validate.cpp
  open.cpp
  isolated.cpp
  trace.cpp
  dataset.cpp
  dump.cpp
  trajectories.cpp)
target_include_directories(davn_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(davn_formats PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(davn_formats PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(davn_formats
  PUBLIC davn_traffic davn_ingest davn_models davn_schemas davn_common
  PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json)
