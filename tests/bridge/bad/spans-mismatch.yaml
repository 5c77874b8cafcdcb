# expect: :13:15: spans_m[1] = 45 m does not match supports[1] to supports[2] (x 40 m to 80 m = 40 m)
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}
girder:
  depth_m: 3
  bottom_width_m: 5
profile:
  start_z_m: 15
spans_m: [40, 45]
