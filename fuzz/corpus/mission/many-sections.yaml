# Every section at once, each with a field or two (docs/missions.md), so mutations reach every loader.
mission: {control_rate_hz: 2, log_rate_hz: 5, progress_interval_s: 0}
vehicle: {preset: iris}
lidars:
  horizontal: {rotation_rate_hz: 2, sample_rate_hz: 1000, noise_sigma_m: 0.01}
  vertical: {range_max_m: 40, dropout_probability: 0.05}
camera: {horizontal_fov_deg: 85.8, frame_rate_hz: 2}
wind:
  mean_speed_mps: 2
  toward_deg: 45
  turbulence_scale: 1.0
  gusts: [{start_s: 10, duration_s: 2, peak_mps: 5, toward_deg: 0}]
clutter:
  trees: [{base_m: [5, 10, 0], height_m: 6, trunk_radius_m: 0.2, crown_radius_m: 2, crown_height_m: 3}]
  random_trees: 3
  random_region_min_m: [0, 0, 0]
  random_region_max_m: [20, 20, 0]
sim: {physics_rate_hz: 500, seed: 3}
planning: {solver: auto}
control: {standoff_m: 4.5}
supervisor: {hop_odometry: false}
perception: {}
