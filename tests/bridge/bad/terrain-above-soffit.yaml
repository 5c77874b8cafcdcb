# expect: :15:5: terrain[1] at x 40 m (z 13 m) reaches the soffit (z 12 m)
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
terrain:
  - {x_m: 0, z_m: 0}
  - {x_m: 40, z_m: 13}
