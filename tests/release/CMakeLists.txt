# SPDX-License-Identifier: MIT
davn_add_test(test_release DATA
  LIBS davn_formats fmt::fmt nlohmann_json::nlohmann_json
  SOURCES release.cpp)
