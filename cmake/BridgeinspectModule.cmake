# bi_add_module(NAME SOURCES ... [DEPS ...] [PUBLIC_LIBS ...])
#   One static library per module, target `bi_<name>`, alias `bi::<name>`.
#   DEPS are other project modules (by short name); the allowed arrows are in DESIGN.md and
#   checked by tests/architecture.
function(bi_add_module name)
  cmake_parse_arguments(ARG "INTERFACE" "" "SOURCES;DEPS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target bi_${name})
  set(dep_targets)
  foreach(dep IN LISTS ARG_DEPS)
    list(APPEND dep_targets bi_${dep})
  endforeach()
  if(ARG_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${target} INTERFACE ${dep_targets} ${ARG_PUBLIC_LIBS})
  else()
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${target} PUBLIC ${dep_targets} ${ARG_PUBLIC_LIBS} bi_sanitize
                                    PRIVATE ${ARG_PRIVATE_LIBS} bi_warnings)
  endif()
  set_property(GLOBAL APPEND PROPERTY BI_MODULE_TARGETS ${target})
  set_property(TARGET ${target} PROPERTY BI_MODULE_DEPS "${ARG_DEPS}")
  add_library(bi::${name} ALIAS ${target})
endfunction()

# bi_add_test(NAME SOURCES ... LIBS ...): one GoogleTest executable, registered with CTest.
# Tests run from the source root so relative paths like examples/ work.
function(bi_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                                        bi_warnings bi_sanitize)
  target_compile_definitions(${name} PRIVATE
    BI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BI_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    BI_CLI_PATH="$<TARGET_FILE:bridgeinspect>")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  include(GoogleTest)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${name})
endfunction()
