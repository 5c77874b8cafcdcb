# planning_bench: the paper's 11-surface instance (build, solve exactly, whole plan) and the
# VTTI all-faces plan. Figures and commands: docs/benchmarks.md, "Coverage planning".
add_executable(planning_bench planning_bench.cpp)
target_link_libraries(planning_bench PRIVATE bi::planning benchmark::benchmark bi_warnings)
target_compile_definitions(planning_bench PRIVATE BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
