# SPDX-License-Identifier: MIT
# The Python package (python/davn) and the examples that use it, under
# Debian's Python and pytest. One session: its fixtures make the small
# sweeps once with the davn binary in $DAVN. The package is the build
# tree's python/, laid out as installed (its native module and dist-info);
# DAVN_VERSION is the version its metadata must have.
add_test(NAME python_package
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "DAVN_VERSION=${PROJECT_VERSION}"
        "DAVN=$<TARGET_FILE:davn>" PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
if(DAVN_SANITIZE)
  list(APPEND env "LD_PRELOAD=${DAVN_PYTHON_PRELOAD}" ASAN_OPTIONS=detect_leaks=0)
endif()
set_tests_properties(python_package PROPERTIES ENVIRONMENT "${env}" TIMEOUT 900)
