# A small two-span bridge on a crest vertical curve: a starting point for your own bridge and
# a check of the deck profile. Abutments at both ends, one column in the middle; the right
# face and the soffit are inspected.
#
# Surfaces: right face A (span 1), B (the column), C (span 2); soffits BOT-A, BOT-C.
#
# This bridge is low: near the abutments its soffit sweep, 3 m under the soffit, runs about
# 1.5 m above the ground. `bridgeinspect plan` therefore refuses the soffits (exit 2, naming
# BOT-A and BOT-C): no way onto them keeps the planner's 3 m hop clearance
# (planning.hop_clearance_m, docs/planning.md).
# It is kept as the surface builder's example of a curved, graded deck; to plan and fly it,
# inspect the right face only (`faces: [right]`).
# Deck profile: +3 % from x = 0, a 60 m crest curve from x = 20 m to x = 80 m, then -2 %.
format: model
name: two-span-curve

supports:
  - {kind: abutment, x_m: 0,   width_m: 4, depth_m: 10, ground_z_m: 8}
  - {kind: column,   x_m: 50,  width_m: 2, depth_m: 5}    # ground from the terrain below
  - {kind: abutment, x_m: 100, width_m: 4, depth_m: 10, ground_z_m: 9}

girder:
  depth_m: 2.5
  bottom_width_m: 5.0
  deck_width_m: 9.0       # 2 m overhangs on each side
  deck_thickness_m: 0.25

profile:
  start_z_m: 12.0
  grade_pct: 3.0
  vertical_curve: {start_x_m: 20, length_m: 60, end_grade_pct: -2.0}

terrain:
  - {x_m: -20, z_m: 8}
  - {x_m: 50,  z_m: 0}
  - {x_m: 120, z_m: 9}

inspect:
  faces: [right, bottom]
  standoff_m: 3.0
  sweep_below_top_m: 1.5
  column_foot_clearance_m: 3.0
