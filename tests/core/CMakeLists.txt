bi_add_test(core_tests SOURCES yaml_reader_test.cpp input_error_test.cpp LIBS bi::core)
