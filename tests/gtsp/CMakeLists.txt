bi_add_test(gtsp_tests
  SOURCES
    exact_test.cpp
    gtsplib_test.cpp
    instance_test.cpp
    lns_test.cpp
    lns_moves_test.cpp
    noon_bean_test.cpp
    cli_gtsp_test.cpp
    generate_test.cpp
  LIBS bi::gtsp nlohmann_json::nlohmann_json)
add_dependencies(gtsp_tests bridgeinspect)
