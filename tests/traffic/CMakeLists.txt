# SPDX-License-Identifier: MIT
davn_add_test(test_traffic DATA
  LIBS davn_traffic davn_ingest nlohmann_json::nlohmann_json
  SOURCES parameters.cpp routes.cpp run.cpp scenario.cpp scenario_runs.cpp)
