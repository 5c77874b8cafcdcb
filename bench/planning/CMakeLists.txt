# planning_bench: the paper's 11-surface instance (build, solve exactly, whole plan) and the
# VTTI all-faces plan. Figures and commands: docs/benchmarks.md, "Coverage planning".
add_executable(planning_bench planning_bench.cpp)
target_link_libraries(planning_bench PRIVATE bi::planning benchmark::benchmark bi_warnings)
target_compile_definitions(planning_bench PRIVATE BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# hop_planning_bench: hops through free space (the reference graph's searches) on the
# examples and on generated bridges. Figures and commands: docs/planning.md.
add_executable(hop_planning_bench hop_planning_bench.cpp)
target_link_libraries(hop_planning_bench PRIVATE bi::planning benchmark::benchmark bi_warnings)
target_compile_definitions(hop_planning_bench PRIVATE BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
