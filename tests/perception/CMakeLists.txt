bi_add_test(perception_tests
  SOURCES scan_points_test.cpp hough_test.cpp perception_test.cpp accuracy_test.cpp
          robustness_test.cpp
  LIBS bi::perception)

# Replaces the global operator new: its own binary.
bi_add_test(perception_allocation_tests
  SOURCES allocation_test.cpp
  LIBS bi::perception)
