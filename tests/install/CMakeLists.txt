# SPDX-License-Identifier: MIT
# `cmake --install` into a temporary prefix, then the installed davn run
# outside the source tree (needs SUMO, like the traffic tests).
# DAVN_VERSION: what the Python package's dist-info must say.
add_test(NAME install.prefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} $<TARGET_FILE:davn>)
set_tests_properties(install.prefix PROPERTIES TIMEOUT 120
  ENVIRONMENT "DAVN_PYTHON_PRELOAD=${DAVN_PYTHON_PRELOAD};DAVN_VERSION=${PROJECT_VERSION}")

# `make package`: the .deb, its Depends and contents (needs dpkg-dev), and
# its Python package unpacked, over a dataset its davn makes of a fixture.
add_test(NAME install.package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/data/fixtures/ring-small)
set_tests_properties(install.package PROPERTIES TIMEOUT 300 RESOURCE_LOCK cpack
  ENVIRONMENT "DAVN_PYTHON_PRELOAD=${DAVN_PYTHON_PRELOAD};DAVN_VERSION=${PROJECT_VERSION}")
