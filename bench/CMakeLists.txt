# SPDX-License-Identifier: MIT
# Benchmarks: run by `make bench` (bench/run), never by the tests.

add_executable(bench_models models.cpp)
target_link_libraries(bench_models PRIVATE davn_models)
