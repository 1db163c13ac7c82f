# SPDX-License-Identifier: MIT
# Real engines on this machine: Snakemake, and a single-node Slurm that the
# test starts and stops (slurm-cluster.sh). A missing engine fails the test.
foreach(mode snakemake-local slurm-snakemake slurm-array benchmark-snakemake)
  add_test(NAME engines.${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/engines.sh ${mode} $<TARGET_FILE:davn> ${PROJECT_SOURCE_DIR})
  set_tests_properties(engines.${mode} PROPERTIES TIMEOUT 900 RESOURCE_LOCK slurm-ports)
endforeach()
