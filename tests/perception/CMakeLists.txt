bi_add_test(perception_tests
  SOURCES scan_points_test.cpp
  LIBS bi::perception)
