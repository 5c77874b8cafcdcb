# libFuzzer targets, one per reader of user files (clang only). scripts/fuzz.sh configures a
# build with -fsanitize=fuzzer-no-link,address,undefined for the libraries, builds these and
# runs each on its seeds (scripts/fuzz.sh says which).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BI_FUZZ=ON needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(or run scripts/fuzz.sh)")
endif()

set(_bi_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

# bi_add_fuzzer(NAME SOURCE LIBS...)
function(bi_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} bi_warnings)
  target_compile_options(${name} PRIVATE ${_bi_fuzz_flags})
  target_link_options(${name} PRIVATE ${_bi_fuzz_flags})
  target_compile_definitions(${name} PRIVATE BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# The bridge description (`validate`, `plan`, `simulate` read it).
bi_add_fuzzer(bridge_load_fuzzer bridge_load_fuzzer.cpp bi::bridge)
# GTSPLIB instances and TOUR files (`gtsp`).
bi_add_fuzzer(gtsplib_fuzzer gtsplib_fuzzer.cpp bi::gtsp)
# The scan JSON of `lines`, through perception; the command's file is compiled in.
bi_add_fuzzer(lines_scan_fuzzer lines_scan_fuzzer.cpp bi::perception CLI11::CLI11 fmt::fmt
              nlohmann_json::nlohmann_json)
# The mission file (`simulate --mission`), read as `simulate` reads it.
bi_add_fuzzer(mission_settings_fuzzer mission_settings_fuzzer.cpp bi::mission bi::planning
              bi::sim bi::bridge)
# The real-scan logs (CARMEN, YDLIDAR) the perception tests and benches read.
bi_add_fuzzer(scan_log_fuzzer scan_log_fuzzer.cpp bi::perception)
