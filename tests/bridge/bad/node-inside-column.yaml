# expect: :6:5: surface B: node 7 at (40, -7, 12.5) m is inside supports[1] or less than 1 m above it, where no drone can fly: the support is too wide or deep (or too close to another) for this standoff
format: model
name: small
supports:
  - {kind: column, x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40, width_m: 2, depth_m: 20, ground_z_m: 0}
  - {kind: column, x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}
girder:
  depth_m: 3
  bottom_width_m: 5
profile:
  start_z_m: 15
