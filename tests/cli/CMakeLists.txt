bi_add_test(cli_tests SOURCES cli_test.cpp)
add_dependencies(cli_tests bridgeinspect)
