# The paper's full-scale simulation bridge (Fig. "Bridge used for full scale simulations"):
# one side face of a box girder bridge on six columns, five girder spans between them.
# Inspected face: the right face (the side at -y, seen from a drone standing at -y).
#
# Surfaces this file produces (bridgeinspect surfaces examples/paper-five-span.yaml):
#   columns A C E G I K, girder spans B D F H J  ->  11 surfaces A..K, 22 nodes.
#   Node k (1..11) is the first end of surface k (column foot / girder's low-x end), node k+11
#   the other end (column top / girder's high-x end), as in the paper's figures.
#
# The paper gives no dimensions for its Gazebo model; these are plausible values for a
# highway box girder bridge of that shape (a plain SketchUp box: vertical webs, no overhang).
# All lengths in metres; docs/bridge-format.md documents every field.
format: model
name: paper-five-span

# Supports along the bridge axis (x = 0 at the first column's centre line).
# width_m is along the bridge, depth_m across it; ground_z_m is the ground at the foot.
supports:
  - {kind: column, x_m: 0,   width_m: 3, depth_m: 6, ground_z_m: 0}   # A
  - {kind: column, x_m: 45,  width_m: 3, depth_m: 6, ground_z_m: 0}   # C
  - {kind: column, x_m: 90,  width_m: 3, depth_m: 6, ground_z_m: 0}   # E
  - {kind: column, x_m: 135, width_m: 3, depth_m: 6, ground_z_m: 0}   # G
  - {kind: column, x_m: 180, width_m: 3, depth_m: 6, ground_z_m: 0}   # I
  - {kind: column, x_m: 225, width_m: 3, depth_m: 6, ground_z_m: 0}   # K

# Optional: the span lengths, checked against the support positions (within 1 cm).
spans_m: [45, 45, 45, 45, 45]

# The box girder: constant depth 4 m (deck top to soffit), 6 m wide, vertical webs and a deck
# flush with them, so each girder face is one 4 m x 45 m rectangle.
girder:
  depth_m: 4.0
  bottom_width_m: 6.0
  web_inclination_deg: 0
  deck_width_m: 6.0
  deck_thickness_m: 0.3

# The deck's vertical profile: level, 20 m above the ground datum.
profile:
  start_z_m: 20.0
  grade_pct: 0

# Flat ground at the datum, under and around the bridge.
terrain:
  - {x_m: -50, z_m: 0}
  - {x_m: 275, z_m: 0}

inspect:
  faces: [right]
  standoff_m: 4.5               # every surface kind, as in the paper
  # As in the paper: 2.5 m below the girder's top edge. From 4.5 m the GoPro's 16:9 frame
  # (55 deg vertically) spans 4.5 m of the face, so level it would leave the web's top 0.3 m
  # out of frame; the gimbal tilts up to the web's middle, seen in the vertical scan.
  sweep_below_top_m: 2.5
  column_foot_clearance_m: 3.0  # column foot nodes 3 m above the ground (beyond the 2.5 m minimum)

# Take-off point: on the ground at the foot of column K, at the standoff off its face, so the
# planner needs no --start option.
launch: {x_m: 225, y_m: -7.5, z_m: 0}
