# expect: :11:24: girder.web_inclination_deg makes the soffit vanish where the girder is deepest (9 m): the webs would meet above the bottom; use a smaller inclination or a wider bottom_width_m
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}
girder:

  bottom_width_m: 1
  web_inclination_deg: 40
  depth_at_supports_m: [3, 9, 3]
profile:
  start_z_m: 15
