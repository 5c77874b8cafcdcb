# expect: :11:17: girder.deck_width_m = 4 m is narrower than the top of the box (5 m from bottom_width_m and web_inclination_deg)
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}
girder:
  depth_m: 3
  bottom_width_m: 5
  deck_width_m: 4
profile:
  start_z_m: 15
