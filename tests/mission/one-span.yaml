# A short bridge for end-to-end mission tests: the paper's section (4 m box girder 20 m up,
# 3 m x 6 m columns) over one 30 m span, right face only: surfaces A (column), B (girder),
# C (column).
format: model
name: one-span
supports:
  - {kind: column, x_m: 0,  width_m: 3, depth_m: 6, ground_z_m: 0}
  - {kind: column, x_m: 30, width_m: 3, depth_m: 6, ground_z_m: 0}
girder:
  depth_m: 4.0
  bottom_width_m: 6.0
  web_inclination_deg: 0
  deck_width_m: 6.0
  deck_thickness_m: 0.3
profile:
  start_z_m: 20.0
  grade_pct: 0
terrain:
  - {x_m: -50, z_m: 0}
  - {x_m: 80, z_m: 0}
inspect:
  faces: [right]
  standoff_m: 4.5
  sweep_below_top_m: 2.0
  column_foot_clearance_m: 3.0
launch: {x_m: 30, y_m: -7.5, z_m: 0}
