# SPDX-License-Identifier: MIT
davn_add_test(test_release DATA
  LIBS davn_formats fmt::fmt nlohmann_json::nlohmann_json
  SOURCES release.cpp)

# croissant.json read as JSON-LD by rdflib, offline, under Debian's Python
# (python3-rdflib, python3-h5py), over a release of a small sweep (SUMO).
add_test(NAME release.croissant
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/croissant.py $<TARGET_FILE:davn> ${PROJECT_SOURCE_DIR})
set_tests_properties(release.croissant PROPERTIES TIMEOUT 300
  ENVIRONMENT "DAVN_DATA_DIR=${PROJECT_SOURCE_DIR}/data;PYTHONDONTWRITEBYTECODE=1")
