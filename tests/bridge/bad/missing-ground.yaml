# expect: :5:5: supports[0] needs ground_z_m (the ground elevation at its foot) when the file has no terrain
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 5}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5}
girder:
  depth_m: 3
  bottom_width_m: 5
profile:
  start_z_m: 15
