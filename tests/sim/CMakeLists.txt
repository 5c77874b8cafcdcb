bi_add_test(sim_tests
  SOURCES bvh_test.cpp lidar_test.cpp vehicle_test.cpp wind_test.cpp camera_test.cpp
          simulator_test.cpp
  LIBS bi::sim)
