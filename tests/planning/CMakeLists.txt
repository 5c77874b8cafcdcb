bi_add_test(planning_tests
  SOURCES planner_test.cpp plan_json_test.cpp structure_view_test.cpp mission_planning_test.cpp
          plan_cli_test.cpp slab_edges_test.cpp hop_clearance_test.cpp sweep_clearance_test.cpp
          free_space_test.cpp
          sweep_placement_test.cpp generated_plans_test.cpp take_off_and_queries_test.cpp
  LIBS bi::planning)
# The CLI tests run the built program.
add_dependencies(planning_tests bridgeinspect)
