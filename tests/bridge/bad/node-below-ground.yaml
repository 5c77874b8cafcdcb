# expect: :14:3: surface BOT-B: node 1 at (14, 0, -1) m is not at least 0.5 m above the ground (z 0 m): raise the bridge, lower the terrain or reduce the standoff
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
  faces: [bottom]
  standoff_m: {bottom: 13}
