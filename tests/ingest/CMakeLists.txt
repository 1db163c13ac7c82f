# SPDX-License-Identifier: MIT
davn_add_test(test_ingest_reader
  LIBS davn_ingest ZLIB::ZLIB
  SOURCES fcd_reader.cpp collisions.cpp gzip.cpp net.cpp)

# The trace against Python's own XML parser (Debian's python3-h5py).
if(EXISTS /usr/bin/python3)
  foreach(run ring-small ring-collision)
    add_test(NAME ingest_matches_python_xml_${run}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_fcd_xml.py $<TARGET_FILE:davn>
                     ${PROJECT_SOURCE_DIR}/data/fixtures/${run} ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
endif()

# Fuzz smoke for CI: the libFuzzer target's entry point driven by a plain
# main over the seed corpus and 100000 deterministic mutations (a few
# seconds; real coverage-guided fuzzing is `make fuzz`).
add_executable(fuzz_fcd_replay ${PROJECT_SOURCE_DIR}/fuzz/fcd.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
target_link_libraries(fuzz_fcd_replay PRIVATE davn_ingest davn_common davn_flags)
add_test(NAME ingest_fuzz_smoke
         COMMAND fuzz_fcd_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/fcd 100000 1)
