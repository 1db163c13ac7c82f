# SPDX-License-Identifier: MIT
# Benchmarks: run by `make bench` (bench/run), never by the tests.

add_executable(bench_models models.cpp)
target_link_libraries(bench_models PRIVATE davn_models)

add_executable(bench_ingest ingest.cpp)
target_link_libraries(bench_ingest PRIVATE davn_pipeline davn_ingest davn_flags PkgConfig::LIBDEFLATE PkgConfig::ISAL
                      ZLIB::ZLIB)
