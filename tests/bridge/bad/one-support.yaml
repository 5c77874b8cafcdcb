# expect: :3:3: supports needs at least 2 items, got 1
supports:
  - {x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}
girder: {depth_m: 3, bottom_width_m: 5}
profile: {start_z_m: 15}
