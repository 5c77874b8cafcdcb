# Scenario bridge for the failsafe tests: one 24 m span of the paper's 4 m x 6 m box girder,
# deck top 16 m up, on two columns 3 m wide but only 4 m deep, so each column face stands 1 m
# behind the web above it (a GR sweep sees the web alone, then the column below it set back).
# Right face only: A (column), B (girder), C (column).
format: model
name: scenario-span-set-back
supports:
  - {kind: column, x_m: 0,  width_m: 3, depth_m: 4, ground_z_m: 0}
  - {kind: column, x_m: 24, width_m: 3, depth_m: 4, ground_z_m: 0}
girder:
  depth_m: 4.0
  bottom_width_m: 6.0
  web_inclination_deg: 0
  deck_width_m: 6.0
  deck_thickness_m: 0.3
profile:
  start_z_m: 16.0
  grade_pct: 0
terrain:
  - {x_m: -50, z_m: 0}
  - {x_m: 75, z_m: 0}
inspect:
  faces: [right]
  standoff_m: 4.5
  sweep_below_top_m: 2.5
  column_foot_clearance_m: 3.0
