# SPDX-License-Identifier: MIT
# libFuzzer targets (clang, -DDAVN_FUZZ=ON; `make fuzz` runs them via fuzz/run).
# The ingest library is instrumented too, so coverage guides the search
# through our code around pugixml.
set(DAVN_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
target_compile_options(davn_ingest PRIVATE ${DAVN_FUZZ_FLAGS})
target_compile_options(davn_common PRIVATE -fsanitize=address,undefined)

add_executable(fuzz_fcd fcd.cpp)
target_link_libraries(fuzz_fcd PRIVATE davn_ingest davn_common davn_flags)
target_compile_options(fuzz_fcd PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(fuzz_fcd PRIVATE -fsanitize=fuzzer,address,undefined)
