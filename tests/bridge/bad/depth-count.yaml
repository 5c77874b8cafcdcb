# expect: :9:24: girder.depth_at_supports_m lists 2 depths for 3 supports: give one per support
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}
girder:
  depth_at_supports_m: [3, 4]
  bottom_width_m: 5
profile:
  start_z_m: 15
