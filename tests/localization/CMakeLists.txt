bi_add_test(localization_tests SOURCES structure_map_test.cpp localizer_test.cpp
            LIBS bi::localization bi::sim bi::bridge)
