# The paper's settings, spelled out: a DJI S900 flown by PX4 in offboard velocity mode, two
# Scanse Sweep LiDARs at 2 Hz, a GoPro Hero7 at 4K, control at the LiDAR rate, no wind.
# Every field, unit, default and range: docs/missions.md.
mission:
  control_rate_hz: 2          # the supervisor runs at the LiDAR rate
  log_rate_hz: 5              # trajectory.csv rows per simulated second
  time_limit_factor: 2        # watchdog: 2 x the plan's duration ...
  time_limit_margin_s: 300    # ... + 5 minutes
  progress_interval_s: 60     # a progress line every simulated minute
vehicle:
  preset: s900
lidars:
  horizontal: {rotation_rate_hz: 2, sample_rate_hz: 1000, range_max_m: 40}
  vertical: {rotation_rate_hz: 2, sample_rate_hz: 1000, range_max_m: 40}
camera:
  width_px: 3840
  height_px: 2160
  horizontal_fov_deg: 85.8
  max_gsd_mm: 3.0
  cell_size_m: 0.5
wind:
  mean_speed_mps: 0
sim:
  physics_rate_hz: 500
  seed: 1
planning:
  nominal_speed_mps: 0.5
  lidar_range_m: 40
