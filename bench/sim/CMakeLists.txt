add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE bi::sim benchmark::benchmark bi_warnings)
target_compile_definitions(sim_bench PRIVATE BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
