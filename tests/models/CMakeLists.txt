# SPDX-License-Identifier: MIT
davn_add_test(test_models
  LIBS davn_models
  SOURCES params.cpp channel.cpp energy.cpp queue.cpp delay.cpp safety.cpp rng.cpp
          trajectory.cpp placement.cpp geometry.cpp step.cpp step_paths.cpp)

# The lane objects of models/ must not share functions across instruction sets.
set(lane_objects)
foreach(variant IN LISTS DAVN_LANES)
  list(APPEND lane_objects $<TARGET_OBJECTS:davn_lanes_${variant}>)
endforeach()
add_test(NAME models.lanes_symbols
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lanes_symbols.sh ${CMAKE_NM} ${lane_objects})
