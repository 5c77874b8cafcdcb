# core: shared vocabulary (errors, exit codes, messages) and the YAML field reader every input
# file goes through. yaml-cpp is public because yaml_reader.hpp hands out YAML::Node.
bi_add_module(core
  SOURCES yaml_reader.cpp
  PUBLIC_LIBS Eigen3::Eigen yaml-cpp)
