bi_add_module(autonomy
  SOURCES clearance.cpp event_log.cpp supervisor_config.cpp supervisor_config_yaml.cpp supervisor_types.cpp supervisor_core.cpp supervisor.cpp
          line_odometry.cpp web_aim.cpp safety_layer_config.cpp safety_layer.cpp
  DEPS core geometry planning perception localization control)
