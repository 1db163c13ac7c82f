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
  step.cpp)
target_include_directories(davn_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(davn_models PUBLIC davn_common PRIVATE Eigen3::Eigen)
