# SPDX-License-Identifier: MIT
davn_add_test(test_models
  LIBS davn_models
  SOURCES params.cpp channel.cpp energy.cpp queue.cpp delay.cpp safety.cpp rng.cpp
          trajectory.cpp placement.cpp geometry.cpp step.cpp)
