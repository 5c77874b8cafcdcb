bi_add_module(control
  SOURCES pid.cpp control_config.cpp control_config_yaml.cpp routine_table.cpp surface_follower.cpp
  DEPS core geometry perception)
