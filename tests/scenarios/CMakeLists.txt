# SPDX-License-Identifier: MIT
# The independent recomputation of datasets (recompute.py, numpy and h5py
# from Debian) over replay configs other than the defaults, on a fixture
# (no SUMO).
add_test(NAME scenarios.configs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/configs.sh $<TARGET_FILE:davn> ${PROJECT_SOURCE_DIR})
set_tests_properties(scenarios.configs PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
