# libFuzzer targets for the input loaders (clang only). scripts/fuzz.sh configures a build
# with -fsanitize=fuzzer-no-link,address,undefined for the libraries, builds these and runs
# them on a seed corpus of examples/ and tests/bridge/bad/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BI_FUZZ=ON needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(or run scripts/fuzz.sh)")
endif()

set(_bi_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
add_executable(bridge_load_fuzzer bridge_load_fuzzer.cpp)
target_link_libraries(bridge_load_fuzzer PRIVATE bi::bridge bi_warnings)
target_compile_options(bridge_load_fuzzer PRIVATE ${_bi_fuzz_flags})
target_link_options(bridge_load_fuzzer PRIVATE ${_bi_fuzz_flags})
