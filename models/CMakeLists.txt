# SPDX-License-Identifier: MIT
# Pure physics, queueing and trajectories. The only library that uses Eigen.
add_library(davn_models STATIC
  params.cpp
  channel.cpp
  energy.cpp
  queue.cpp
  safety.cpp
  trajectory.cpp
  placement.cpp
  geometry.cpp
  step.cpp
  step_reference.cpp)
target_include_directories(davn_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_models PUBLIC davn_common PRIVATE Eigen3::Eigen)

# The step kernel's lanes, built once per instruction set the binary may
# dispatch to (models/step.cpp picks one at run time). None uses FMA: every
# variant must round as the baseline does.
set(DAVN_LANES baseline)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  list(APPEND DAVN_LANES avx2 avx512)
  set(DAVN_LANES_X86 DAVN_LANES_X86)
endif()
target_compile_definitions(davn_models PRIVATE ${DAVN_LANES_X86})
set(DAVN_LANES_FLAGS_baseline "")
set(DAVN_LANES_FLAGS_avx2 -mavx2 -mno-fma)
set(DAVN_LANES_FLAGS_avx512 -mavx512f -mno-fma)
foreach(variant IN LISTS DAVN_LANES)
  add_library(davn_lanes_${variant} OBJECT step_lanes.cpp)
  target_include_directories(davn_lanes_${variant} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(davn_lanes_${variant} PRIVATE davn_flags)
  target_compile_definitions(davn_lanes_${variant} PRIVATE DAVN_LANES=${variant} ${DAVN_LANES_X86})
  # -Wno-psabi: the lanes never cross a call between variants.
  target_compile_options(davn_lanes_${variant} PRIVATE ${DAVN_LANES_FLAGS_${variant}} -Wno-psabi)
  target_sources(davn_models PRIVATE $<TARGET_OBJECTS:davn_lanes_${variant}>)
endforeach()
set(DAVN_LANES ${DAVN_LANES} PARENT_SCOPE)
