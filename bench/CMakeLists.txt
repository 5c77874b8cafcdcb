# Google Benchmark programs, one folder per module. Peers (OpenCV, PCL) only with
# -DBI_BENCH_PEERS=ON. Results and the commands that produced them: docs/benchmarks.md.
foreach(module IN LISTS BI_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
