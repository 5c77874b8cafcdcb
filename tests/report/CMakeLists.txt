bi_add_test(report_tests
  SOURCES report_test.cpp
  LIBS bi::report bi::mission)
