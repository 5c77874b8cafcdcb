bi_add_module(control
  SOURCES pid.cpp
  DEPS core geometry)
