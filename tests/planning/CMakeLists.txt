bi_add_test(planning_tests
  SOURCES planner_test.cpp plan_json_test.cpp structure_view_test.cpp
  LIBS bi::planning)
