# SPDX-License-Identifier: MIT
# The Python package for Debian's python3: davn/ (pure Python), its native
# module davn._davn (the environment over the replay's kernel) and its
# metadata, davn-VERSION.dist-info, made from pyproject.toml (its entry
# point registers xarray's engine "davn"). The build tree's python/ is laid
# out as the installed dist-packages, so PYTHONPATH=build/CONFIG/python.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)  # not a python3 earlier on PATH
endif()
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(DAVN_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)
set(package_dir ${DAVN_PYTHON_BUILD_DIR}/davn)

# build/CONFIG/python/davn is a real folder, so that the native module is
# not written into the sources, holding a link per source file, so that an
# edit of one needs no rebuild. A new or removed file re-runs the configure.
if(IS_SYMLINK ${package_dir})
  file(REMOVE ${package_dir})  # the link to the whole source folder of earlier builds
endif()
file(GLOB old ${DAVN_PYTHON_BUILD_DIR}/_davn*.so)
if(old)
  file(REMOVE ${old})  # the top-level module of earlier builds: it would hide an `import _davn` left over
endif()
file(MAKE_DIRECTORY ${package_dir})
file(GLOB sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/davn ${CMAKE_CURRENT_SOURCE_DIR}/davn/*.py)
file(GLOB links RELATIVE ${package_dir} ${package_dir}/*.py)
foreach(f IN LISTS links)
  if(IS_SYMLINK ${package_dir}/${f} AND NOT f IN_LIST sources)
    file(REMOVE ${package_dir}/${f})
  endif()
endforeach()
foreach(f IN LISTS sources)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/davn/${f} ${package_dir}/${f} SYMBOLIC)
endforeach()

pybind11_add_module(_davn MODULE _davn.cpp)
target_link_libraries(_davn PRIVATE davn_pipeline davn_flags)
target_include_directories(_davn PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(_davn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The metadata, at configure time: pyproject.toml is its one home, and
# dist_info.py refuses a version other than project()'s.
set(DAVN_DIST_INFO davn-${PROJECT_VERSION}.dist-info)
file(GLOB stale LIST_DIRECTORIES true ${DAVN_PYTHON_BUILD_DIR}/davn-*.dist-info)
list(REMOVE_ITEM stale ${DAVN_PYTHON_BUILD_DIR}/${DAVN_DIST_INFO})
if(stale)
  file(REMOVE_RECURSE ${stale})  # an earlier version's: two would both be found
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml ${CMAKE_CURRENT_SOURCE_DIR}/dist_info.py)
execute_process(
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dist_info.py ${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml
          ${PROJECT_VERSION} ${DAVN_PYTHON_BUILD_DIR}/${DAVN_DIST_INFO}
  RESULT_VARIABLE status ERROR_VARIABLE error)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cannot make the Python package's metadata: ${error}")
endif()

set(DAVN_PYTHON_BUILD_DIR ${DAVN_PYTHON_BUILD_DIR} PARENT_SCOPE)
set(DAVN_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

# Installed where Debian's python3 looks, for PREFIX /usr/local and /usr alike.
set(DAVN_PYTHON_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
install(TARGETS _davn LIBRARY DESTINATION ${DAVN_PYTHON_DIR}/davn)
install(DIRECTORY davn DESTINATION ${DAVN_PYTHON_DIR}
        PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)
install(DIRECTORY ${DAVN_PYTHON_BUILD_DIR}/${DAVN_DIST_INFO} DESTINATION ${DAVN_PYTHON_DIR})
