bi_add_test(control_tests SOURCES pid_test.cpp LIBS bi::control)
