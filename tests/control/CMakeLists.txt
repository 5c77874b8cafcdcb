bi_add_test(control_tests SOURCES edge_height_test.cpp pid_test.cpp routine_table_test.cpp
            surface_follower_test.cpp
            LIBS bi::control)
