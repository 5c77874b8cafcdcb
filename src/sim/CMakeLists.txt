bi_add_module(sim
  SOURCES config.cpp bvh.cpp world.cpp clutter.cpp lidar.cpp wind.cpp vehicle.cpp camera.cpp
          simulator.cpp faults.cpp as_built.cpp
  DEPS core geometry bridge
  PRIVATE_LIBS fmt::fmt)
