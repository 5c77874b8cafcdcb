# expect: :15:22: inspect.slab_lane_width_m must be > 0.5 m and <= 1000 m, got 0.5 m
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
inspect:
  faces: [top]
  slab_lane_width_m: 0.5
