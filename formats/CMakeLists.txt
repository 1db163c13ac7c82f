# SPDX-License-Identifier: MIT
# The file layouts: the HDF5 layer, the layout model read from schemas/*.json,
# the content hash, the validator, and one reader and one writer per layout.
# The only library that includes HDF5 (in the layer's h5* files alone).
add_library(davn_formats STATIC
  h5.cpp
  h5_attributes.cpp
  h5_dataset.cpp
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
  PUBLIC davn_ingest davn_models davn_schemas davn_common
  PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json)
