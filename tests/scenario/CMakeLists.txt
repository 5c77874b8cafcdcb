# Scenario tests: the eight routines and the supervisor's failsafes flown in the simulator
# through the real mission loop (docs/missions.md, "Scenario tests").
bi_add_test(scenario_tests
  SOURCES routines_test.cpp failsafes_test.cpp missions_test.cpp hops_test.cpp
  LIBS bi::mission bi::sim bi::autonomy bi::planning bi::bridge)
