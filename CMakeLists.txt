cmake_minimum_required(VERSION 3.25)
# C is enabled because PCL's CMake config on Debian 12 needs it (benchmark peers).
project(bridgeinspect VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(BI_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BI_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(BI_BENCH_PEERS "Build benchmark peers that need OpenCV and PCL" OFF)
option(BI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BI_FUZZ "Build libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(BridgeinspectWarnings)   # bi_warnings: the one place warnings-as-errors is set
include(BridgeinspectSanitizers) # bi_sanitize: ASan + UBSan when BI_SANITIZE=ON
include(BridgeinspectModule)     # bi_add_module / bi_add_test helpers
include(BridgeinspectArchitecture) # the allowed module graph

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)

# Modules in dependency order (DESIGN.md: arrows are the only allowed dependencies).
set(BI_MODULES core geometry bridge gtsp planning perception localization control autonomy sim mission report
               campaign)
foreach(module IN LISTS BI_MODULES)
  if(EXISTS ${CMAKE_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

bi_check_architecture()

add_subdirectory(apps/bridgeinspect)

if(BI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(BI_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(BI_FUZZ)
  add_subdirectory(fuzz)
endif()
