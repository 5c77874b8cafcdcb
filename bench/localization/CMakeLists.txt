# One localization step (predict and both scans' updates) beside the perception step on the same
# frames (docs/benchmarks.md, "Localization"). Scans are ray-cast by the simulator.
add_executable(localization_bench localization_bench.cpp)
target_link_libraries(localization_bench PRIVATE bi::localization bi::sim bi::bridge
                                                 benchmark::benchmark bi_warnings)
