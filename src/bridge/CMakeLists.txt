bi_add_module(bridge
  SOURCES surfaces.cpp
  DEPS core geometry
  PRIVATE_LIBS yaml-cpp)
