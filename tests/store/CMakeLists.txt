# SPDX-License-Identifier: MIT
# Writers that meet in one store: sweeps and Snakemake at once, and sweeps
# killed at random (concurrent.sh), against one sweep after another.
foreach(mode together killed)
  add_test(NAME store.${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/concurrent.sh ${mode} $<TARGET_FILE:davn> ${PROJECT_SOURCE_DIR})
  set_tests_properties(store.${mode} PROPERTIES TIMEOUT 600 PROCESSORS 2)
endforeach()
