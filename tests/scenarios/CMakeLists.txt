# SPDX-License-Identifier: MIT
# Every bundled scenario, and two bare folders of SUMO files (plain XML with
# flows, an OpenStreetMap file), from SUMO to a release verified from
# scratch, with the dataset recomputed independently (chain.sh,
# recompute.py). One test each, so that they run side by side; each needs
# SUMO and Debian's Python (numpy, h5py, matplotlib, xarray).
foreach(scenario ring highway grid town plain osm)
  add_test(NAME scenarios.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/chain.sh ${scenario} $<TARGET_FILE:davn> ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenarios.${scenario} PROPERTIES TIMEOUT 300
    ENVIRONMENT "DAVN_DATA_DIR=${PROJECT_SOURCE_DIR}/data;PYTHONDONTWRITEBYTECODE=1")
endforeach()

# The recomputation over other replay configs, on a fixture (no SUMO).
add_test(NAME scenarios.configs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/configs.sh $<TARGET_FILE:davn> ${PROJECT_SOURCE_DIR})
set_tests_properties(scenarios.configs PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
