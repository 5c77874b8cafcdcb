bi_add_test(mission_tests
  SOURCES loop_test.cpp settings_test.cpp end_to_end_test.cpp autonomy_setup_test.cpp
          tracking_test.cpp perception_settings_test.cpp
  LIBS bi::mission nlohmann_json::nlohmann_json)
# The CLI tests run the built program.
add_dependencies(mission_tests bridgeinspect)

# Missions with injected faults and in an as-built world (sim/faults.hpp, sim/as_built.hpp).
bi_add_test(mission_injected_tests SOURCES injected_test.cpp
  LIBS bi::mission nlohmann_json::nlohmann_json)
add_dependencies(mission_injected_tests bridgeinspect)

# The whole paper mission in the issue's wind: a second optimised, far longer under the
# sanitizers, hence the `slow` label (bi_add_test labels a binary with its name only).
add_executable(mission_acceptance_tests acceptance_test.cpp)
target_link_libraries(mission_acceptance_tests PRIVATE bi::mission GTest::gtest GTest::gtest_main
                                                       bi_warnings bi_sanitize)
target_compile_definitions(mission_acceptance_tests PRIVATE BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(mission_acceptance_tests PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(mission_acceptance_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     DISCOVERY_TIMEOUT 60 TEST_LIST mission_acceptance_list)
# Two labels: a list does not survive gtest_discover_tests' PROPERTIES, so set them once the
# discovered tests exist (CTest runs this file after the discovery's own).
set(labels_script ${CMAKE_CURRENT_BINARY_DIR}/mission_acceptance_labels.cmake)
file(WRITE ${labels_script}
     "if(mission_acceptance_list)\n"
     "  set_tests_properties(\${mission_acceptance_list} PROPERTIES\n"
     "                       LABELS \"mission_acceptance_tests;slow\")\n"
     "endif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_script})
