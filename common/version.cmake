# SPDX-License-Identifier: MIT
# Writes OUT from IN with the source tree's current commit, at build time, so
# the commit recorded in outputs is the one built. configure_file rewrites
# OUT only when its text changes, so an unchanged commit rebuilds nothing.
execute_process(
  COMMAND git -C ${SOURCE_DIR} describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE DAVN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(NOT DAVN_GIT_COMMIT)
  set(DAVN_GIT_COMMIT "unknown")
endif()
configure_file(${IN} ${OUT} @ONLY)
