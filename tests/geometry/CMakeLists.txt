bi_add_test(geometry_tests SOURCES polygon_test.cpp ray_mesh_test.cpp distance_test.cpp LIBS bi::geometry)
