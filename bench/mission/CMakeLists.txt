# The mission benchmark needs the autonomy (the Supervisor flies the plan).
if(TARGET bi_autonomy)
  add_executable(mission_bench mission_bench.cpp)
  target_link_libraries(mission_bench PRIVATE bi::mission benchmark::benchmark bi_warnings)
  target_compile_definitions(mission_bench PRIVATE BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
