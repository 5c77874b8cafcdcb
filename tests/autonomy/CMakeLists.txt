bi_add_test(autonomy_tests SOURCES supervisor_test.cpp transitions_test.cpp closed_loop_test.cpp
            clearance_test.cpp line_odometry_test.cpp web_aim_test.cpp safety_layer_test.cpp
            LIBS bi::autonomy)
