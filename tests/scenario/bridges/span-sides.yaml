# Scenario bridge for the side-face routines (GR, GL, CU, CD): the paper's box girder section
# (4 m deep, 6 m wide, webs vertical) over one short 24 m span between two 3 m x 6 m columns,
# deck top 16 m up, so a column sweep is short (foot node 2 m, top node 13.5 m). Both side
# faces are declared: right face A (column), B (girder), C (column); left face L-A, L-B, L-C.
format: model
name: scenario-span-sides
supports:
  - {kind: column, x_m: 0,  width_m: 3, depth_m: 6, ground_z_m: 0}
  - {kind: column, x_m: 24, width_m: 3, depth_m: 6, ground_z_m: 0}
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
  faces: [right, left]
  standoff_m: 4.5
  sweep_below_top_m: 2.5
  column_foot_clearance_m: 3.0
