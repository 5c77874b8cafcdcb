bi_add_test(perception_tests
  SOURCES scan_points_test.cpp hough_test.cpp perception_test.cpp accuracy_test.cpp
          robustness_test.cpp real_scans_test.cpp flush_column_test.cpp heading_filter_test.cpp
          hidden_edge_test.cpp pieces_test.cpp deskew_test.cpp cones_test.cpp
  LIBS bi::perception)

# Replaces the global operator new: its own binary.
bi_add_test(perception_allocation_tests
  SOURCES allocation_test.cpp
  LIBS bi::perception)

bi_add_test(perception_cli_tests
  SOURCES lines_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(perception_cli_tests bridgeinspect)
