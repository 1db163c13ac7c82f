# SPDX-License-Identifier: MIT
# The Python package for Debian's python3: davn/ (pure Python) and the
# native module _davn (the environment over the replay's kernel). In the
# build tree both sit in build/CONFIG/python (davn/ links to the sources, so
# an edit needs no rebuild): PYTHONPATH=build/CONFIG/python.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)  # not a python3 earlier on PATH
endif()
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(DAVN_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)
pybind11_add_module(_davn MODULE _davn.cpp)
target_link_libraries(_davn PRIVATE davn_pipeline davn_flags)
target_include_directories(_davn PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(_davn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DAVN_PYTHON_BUILD_DIR})
file(MAKE_DIRECTORY ${DAVN_PYTHON_BUILD_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/davn ${DAVN_PYTHON_BUILD_DIR}/davn SYMBOLIC)
set(DAVN_PYTHON_BUILD_DIR ${DAVN_PYTHON_BUILD_DIR} PARENT_SCOPE)
set(DAVN_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

# Installed where Debian's python3 looks, for PREFIX /usr/local and /usr alike.
set(DAVN_PYTHON_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
install(TARGETS _davn LIBRARY DESTINATION ${DAVN_PYTHON_DIR})
install(DIRECTORY davn DESTINATION ${DAVN_PYTHON_DIR}
        PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)
