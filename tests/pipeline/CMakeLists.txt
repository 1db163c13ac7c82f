# SPDX-License-Identifier: MIT
davn_add_test(test_h5
  LIBS davn_pipeline
  SOURCES h5.cpp)

davn_add_test(test_config
  LIBS davn_pipeline
  SOURCES config.cpp)

davn_add_test(test_replay
  LIBS davn_pipeline
  SOURCES replay.cpp)
