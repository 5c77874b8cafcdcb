# expect: :11:24: girder.web_inclination_deg must be >= 0 deg and <= 45 deg, got 60 deg
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}
girder:
  depth_m: 3
  bottom_width_m: 1
  web_inclination_deg: 60
profile:
  start_z_m: 15
