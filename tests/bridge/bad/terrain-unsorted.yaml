# expect: :15:11: terrain[1].x_m = -10 m is not greater than the previous point's 0 m: list terrain points in increasing x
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
  - {x_m: -10, z_m: 1}
