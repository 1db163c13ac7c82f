# SPDX-License-Identifier: MIT
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(davn_catch_main OBJECT main.cpp support/run.cpp)
target_link_libraries(davn_catch_main PUBLIC Catch2::Catch2 davn_flags)
target_include_directories(davn_catch_main PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(davn_catch_main PRIVATE
  DAVN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DAVN_BINARY="$<TARGET_FILE:davn>")

# davn_add_test(NAME LIBS <libs...> SOURCES <files...>): one Catch2 executable,
# its cases discovered by ctest. tests/support finds the source tree
# (fixtures) and the davn binary (CLI tests).
#
# Each discovered case runs alone, by its name as a filter. A name the
# filter does not match (Catch2 takes a backslash in it as an escape)
# would run nothing and pass, and so would a case or section that asserts
# nothing. Both fail: Catch2's "No tests ran", and --warn NoAssertions
# (Catch2 2.13 takes one --warn, so NoTests is the output's check).
#
# DATA: the cases read davn's data (data_dir()), which is not beside a test
# binary; DAVN_DATA_DIR names the sources' for them.
function(davn_add_test name)
  cmake_parse_arguments(T "DATA" "" "LIBS;SOURCES" ${ARGN})
  set(env "")
  if(T_DATA)
    set(env ENVIRONMENT "DAVN_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  endif()
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:davn_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 davn_flags davn_common ZLIB::ZLIB ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(${name} davn)
  catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       EXTRA_ARGS --warn NoAssertions
                       PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran" ${env})
endfunction()

# With sanitizers the native Python module is instrumented and python3 is
# not: its runtimes must be preloaded (tests/python, tests/install), and
# Python's own allocations are not leaks.
set(DAVN_PYTHON_PRELOAD "")
if(DAVN_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(DAVN_PYTHON_PRELOAD "${asan} ${ubsan}")
endif()

add_subdirectory(common)
add_subdirectory(ingest)
add_subdirectory(models)
add_subdirectory(traffic)
add_subdirectory(formats)
add_subdirectory(pipeline)
add_subdirectory(release)
add_subdirectory(install)
add_subdirectory(layers)
add_subdirectory(cluster)
add_subdirectory(store)
add_subdirectory(python)
add_subdirectory(scenarios)
