# gtsp_bench: Google Benchmark micro figures (exact solver on the paper-size instance, parser,
# one LNS solve). gtsp_suite: GTSPLIB and the generated set x seeds, printing the docs/benchmarks.md tables.
add_executable(gtsp_bench gtsp_bench.cpp)
target_link_libraries(gtsp_bench PRIVATE bi::gtsp benchmark::benchmark bi_warnings)
target_compile_definitions(gtsp_bench PRIVATE BI_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

add_executable(gtsp_suite gtsp_suite.cpp)
target_link_libraries(gtsp_suite PRIVATE bi::gtsp bi_warnings)
target_compile_definitions(gtsp_suite PRIVATE BI_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                                             BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# gtsp_plan_bench: the GTSP of `bridgeinspect plan examples/paper-five-span.yaml`, built by the
# planner as the command builds it, solved as the planner solves it (solve_time_s).
add_executable(gtsp_plan_bench gtsp_plan_bench.cpp)
target_link_libraries(gtsp_plan_bench PRIVATE bi::planning bi::sim bi::gtsp benchmark::benchmark bi_warnings)
target_compile_definitions(gtsp_plan_bench PRIVATE BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
