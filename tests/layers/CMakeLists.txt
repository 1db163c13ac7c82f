# SPDX-License-Identifier: MIT
# The layer rules of docs/DEVELOPING.md against every #include of the
# source folders.
add_test(NAME layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
