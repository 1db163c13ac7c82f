# SPDX-License-Identifier: MIT
davn_add_test(test_formats
  LIBS davn_pipeline davn_formats ZLIB::ZLIB
  SOURCES h5.cpp trace.cpp layout.cpp released.cpp)
