bi_add_test(mission_tests
  SOURCES loop_test.cpp settings_test.cpp end_to_end_test.cpp autonomy_setup_test.cpp
  LIBS bi::mission nlohmann_json::nlohmann_json)
# The CLI tests run the built program.
add_dependencies(mission_tests bridgeinspect)
