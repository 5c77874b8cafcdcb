# Scenario bridge for the soffit and deck routines (BR, BL under the soffit, TR, TL over the
# deck): the same 24 m span as span-sides.yaml, but only the bottom and top faces declared.
# The soffit (z = 12, y -3..3) has its nodes 4.5 m below it, a standoff short of each column's
# face (x = 6 and x = 18); the deck top (z = 16, y -3..3) has its nodes 4.5 m above it over the
# columns' centre lines (x = 0 and x = 24). The columns stand ahead of a soffit sweep's end.
format: model
name: scenario-span-under-over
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
  faces: [bottom, top]
  standoff_m: 4.5
  column_foot_clearance_m: 3.0
