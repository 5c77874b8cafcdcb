bi_add_test(mission_tests
  SOURCES loop_test.cpp settings_test.cpp
  LIBS bi::mission)
