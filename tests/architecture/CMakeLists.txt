# The onboard modules never include the simulator (the link graph is checked at configure time
# by bi_check_architecture; this checks the source includes).
add_test(NAME architecture.include_boundary
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_include_boundary.cmake)
