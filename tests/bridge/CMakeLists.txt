bi_add_test(bridge_tests
  SOURCES
    test_support.cpp
    model_test.cpp
    surfaces_test.cpp
    slab_lanes_test.cpp
    solids_test.cpp
    photo_test.cpp
    bad_input_test.cpp
    cli_bridge_test.cpp
    generate_test.cpp
  LIBS bi::bridge nlohmann_json::nlohmann_json)
target_include_directories(bridge_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The CLI tests run the built program.
add_dependencies(bridge_tests bridgeinspect)
