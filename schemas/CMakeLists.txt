# SPDX-License-Identifier: MIT
# Versioned file layouts. Each *.json here is compiled into the binary, so
# the writer and the validator read the same description.
file(GLOB DAVN_SCHEMA_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.json)
set(DAVN_SCHEMA_CPP ${CMAKE_CURRENT_BINARY_DIR}/schemas_embedded.cpp)
# A ';' list would split into several arguments: pass it joined with '|'.
string(REPLACE ";" "|" DAVN_SCHEMA_FILE_LIST "${DAVN_SCHEMA_FILES}")
add_custom_command(
  OUTPUT ${DAVN_SCHEMA_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${DAVN_SCHEMA_CPP} "-DFILES=${DAVN_SCHEMA_FILE_LIST}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${DAVN_SCHEMA_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding schema descriptions"
  VERBATIM)
add_library(davn_schemas STATIC ${DAVN_SCHEMA_CPP})
target_include_directories(davn_schemas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_schemas PUBLIC davn_flags)
