bi_add_module(sim
  SOURCES config.cpp bvh.cpp world.cpp clutter.cpp lidar.cpp wind.cpp vehicle.cpp camera.cpp
          simulator.cpp
  DEPS core geometry bridge)
