# GTSP instances, GTSPLIB I/O, Noon–Bean, the exact subset DP and the LNS. A leaf module: it
# depends on no other project module (DESIGN.md).
bi_add_module(gtsp
  SOURCES
    exact.cpp
    generate.cpp
    gtsplib.cpp
    instance.cpp
    lns.cpp
    lns_memetic.cpp
    lns_search.cpp
    lns_work.cpp
    noon_bean.cpp
    parse_error.cpp
    shape_setup.cpp
    solve.cpp
    solve_types.cpp
    tour.cpp
    tsplib_distance.cpp)
