# SPDX-License-Identifier: MIT
# XML -> column arrays, and gzip both ways. The only library that includes
# pugixml and the compression libraries.
add_library(davn_ingest STATIC
  source.cpp
  gzip.cpp
  fcd_chunk.cpp
  chunk_pool.cpp
  fcd_tail.cpp
  fcd_reader.cpp
  collisions.cpp
  fcd_check.cpp
  fcd_stream.cpp
  net.cpp
  routes.cpp)
target_include_directories(davn_ingest PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_ingest PUBLIC davn_common PRIVATE pugixml::static ZLIB::ZLIB PkgConfig::LIBDEFLATE PkgConfig::ISAL)
