bi_add_test(sim_tests
  SOURCES bvh_test.cpp bvh_batch_test.cpp lidar_test.cpp sample_noise_test.cpp vehicle_test.cpp
          wind_test.cpp camera_test.cpp gimbal_test.cpp
          simulator_test.cpp terrain_contact_test.cpp faults_test.cpp as_built_test.cpp
  LIBS bi::sim)

# The `scan` command end to end; separate so the library tests do not wait for the whole CLI.
bi_add_test(sim_cli_tests SOURCES scan_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(sim_cli_tests bridgeinspect)

# The mission file's camera section (mission's reader of it), beside the gimbal it configures.
bi_add_test(sim_camera_settings_tests SOURCES camera_settings_test.cpp LIBS bi::mission)
