# SPDX-License-Identifier: MIT
davn_add_test(test_config DATA
  LIBS davn_pipeline
  SOURCES config.cpp)

davn_add_test(test_replay DATA
  LIBS davn_pipeline
  SOURCES replay.cpp isolated.cpp)

davn_add_test(test_sweep DATA
  LIBS davn_pipeline nlohmann_json::nlohmann_json
  SOURCES sweep.cpp)

davn_add_test(test_plan DATA
  LIBS davn_pipeline nlohmann_json::nlohmann_json
  SOURCES plan.cpp)

davn_add_test(test_golden DATA
  LIBS davn_pipeline
  SOURCES golden.cpp)

davn_add_test(test_examples DATA
  LIBS davn_pipeline
  SOURCES examples.cpp)

davn_add_test(test_placement DATA
  LIBS davn_pipeline nlohmann_json::nlohmann_json
  SOURCES placement.cpp)

davn_add_test(test_scenario DATA
  LIBS davn_pipeline
  SOURCES scenario.cpp)

davn_add_test(test_validate DATA
  LIBS davn_pipeline
  SOURCES validate.cpp)

# The damage campaign (damage_campaign.cpp): single-bit flips of a small
# trace and dataset through davn replay and validate. A few hundred here;
# bench/bench-damage runs a long one.
add_executable(damage_campaign damage_campaign.cpp)
target_link_libraries(damage_campaign PRIVATE davn_common davn_flags)
add_dependencies(damage_campaign davn)
add_test(NAME damage_campaign
         COMMAND damage_campaign $<TARGET_FILE:davn> ${PROJECT_SOURCE_DIR}/data/fixtures/ring-collision
                 ${CMAKE_CURRENT_BINARY_DIR}/damage 400 1)

davn_add_test(test_identity DATA
  LIBS davn_formats fmt::fmt
  SOURCES identity.cpp)

davn_add_test(test_split DATA
  LIBS davn_pipeline nlohmann_json::nlohmann_json
  SOURCES split.cpp)

davn_add_test(test_env DATA
  LIBS davn_pipeline
  SOURCES env.cpp)

davn_add_test(test_traffic_record DATA
  LIBS davn_pipeline
  SOURCES traffic.cpp)

davn_add_test(test_score DATA
  LIBS davn_pipeline nlohmann_json::nlohmann_json
  SOURCES score.cpp score_fields.cpp)

davn_add_test(test_benchmark DATA
  LIBS davn_pipeline
  SOURCES benchmark.cpp)
