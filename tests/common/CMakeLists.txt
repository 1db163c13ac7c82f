# SPDX-License-Identifier: MIT
davn_add_test(test_common
  LIBS davn_common
  SOURCES sha256.cpp files.cpp handover.cpp process.cpp text.cpp cli.cpp data.cpp)
