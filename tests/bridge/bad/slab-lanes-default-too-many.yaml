# expect: :11:17: girder.deck_width_m = 400 m splits the deck top of span 1 (supports[0] to supports[1]) into 58 lanes of the default inspect.slab_lane_width_m (7 m); the limit is 32 per span: set a wider inspect.slab_lane_width_m
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}
girder:
  depth_m: 3
  bottom_width_m: 5
  deck_width_m: 400
profile:
  start_z_m: 15
inspect:
  faces: [top]
