# expect: :16:22: inspect.slab_lane_width_m = 1 m splits the deck top of span 1 (supports[0] to supports[1]) into 100 lanes; the limit is 32 per span: use wider lanes
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}
girder:
  depth_m: 3
  bottom_width_m: 5
  deck_width_m: 100
profile:
  start_z_m: 15
inspect:
  faces: [right, top]
  slab_lane_width_m: 1
