# Scenario bridge for the column routines with columns the default perception accepts: the
# same 24 m span and box girder as span-sides.yaml, on columns 2 m wide along the bridge (not
# the paper's 3 m) and 6 m deep, flush with the webs; the column foot nodes 3 m above the
# ground, outside the supervisor's 2.5 m clearance band. Right face only: A, B, C.
format: model
name: scenario-span-narrow-columns
supports:
  - {kind: column, x_m: 0,  width_m: 2, depth_m: 6, ground_z_m: 0}
  - {kind: column, x_m: 24, width_m: 2, depth_m: 6, ground_z_m: 0}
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
