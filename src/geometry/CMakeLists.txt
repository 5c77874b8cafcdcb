bi_add_module(geometry
  SOURCES polygon.cpp mesh.cpp ray.cpp distance.cpp
  PUBLIC_LIBS Eigen3::Eigen)
