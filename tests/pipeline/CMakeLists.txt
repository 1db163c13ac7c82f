# SPDX-License-Identifier: MIT
davn_add_test(test_config
  LIBS davn_pipeline
  SOURCES config.cpp)

davn_add_test(test_replay
  LIBS davn_pipeline
  SOURCES replay.cpp)

davn_add_test(test_sweep
  LIBS davn_pipeline nlohmann_json::nlohmann_json
  SOURCES sweep.cpp)

davn_add_test(test_golden
  LIBS davn_pipeline
  SOURCES golden.cpp)

davn_add_test(test_examples
  LIBS davn_pipeline
  SOURCES examples.cpp)

davn_add_test(test_validate
  LIBS davn_pipeline
  SOURCES validate.cpp)
