# The Virginia Tech Transportation Institute (VTTI) Smart Road Bridge, Blacksburg, Virginia,
# where the paper's flights were made: a 609 m long, five-span, variable-depth concrete box
# girder bridge on piers up to 53 m tall.
#
# Public figures used: total length 609 m, five spans, tallest pier about 53 m, concrete box
# girder of variable depth. NOT public (or not found), so chosen as plausible values for a
# bridge of this type and said so beside each field: the individual span lengths, pier
# sizes, girder depths, widths and web slope, the deck's elevation and grade, and the valley's
# ground profile. Elevations are relative to a local datum at the creek (z = 0), not to sea
# level. Do not use this file for engineering; it is a realistic test case.
#
# This file asks for every face: both sides, the soffit and the deck top. Surfaces (ids as in
# docs/bridge-format.md): right face A..I (span, pier, span, ... -- the abutments carry no
# inspection surface), left face L-A..L-I, soffits BOT-A BOT-C BOT-E BOT-G BOT-I, deck tops in
# two 7 m lanes per span (the 14 m deck is wider than slab_lane_width_m) TOP-A.1 TOP-A.2 ..
# TOP-I.1 TOP-I.2: 9 + 9 + 5 + 10 = 33 surfaces.
format: model
name: vtti-smart-road

supports:
  # Abutments at both ends: solids for the simulator, no inspection surfaces.
  - {kind: abutment, x_m: 0,   width_m: 6, depth_m: 16, ground_z_m: 50.0}
  # Piers: 4 m along the bridge, 8 m across (assumed); heights follow from the ground below.
  - {kind: column,   x_m: 98,  width_m: 4, depth_m: 8}    # about 30 m tall
  - {kind: column,   x_m: 235, width_m: 4, depth_m: 8}    # about 50 m tall
  - {kind: column,   x_m: 372, width_m: 4, depth_m: 8}    # about 53 m tall: the tallest
  - {kind: column,   x_m: 509, width_m: 4, depth_m: 8}    # about 35 m tall
  - {kind: abutment, x_m: 609, width_m: 6, depth_m: 16, ground_z_m: 56.0}

# Span lengths (assumed split of the public 609 m): 98 + 3 x 137 + 100.
spans_m: [98, 137, 137, 137, 100]

girder:
  # Variable depth (assumed): 7.5 m over the piers, 3.5 m at mid-span and at the abutments,
  # a parabolic haunch between them, as is usual for cantilever-built concrete box girders.
  depth_at_supports_m: [3.5, 7.5, 7.5, 7.5, 7.5, 3.5]
  mid_span_depth_m: 3.5
  haunch: parabolic
  bottom_width_m: 6.5        # where the girder is shallowest (assumed)
  web_inclination_deg: 10    # webs lean out towards the deck (assumed)
  deck_width_m: 14.0         # two lanes with shoulders (assumed)
  deck_thickness_m: 0.3      # (assumed)

profile:
  start_z_m: 60.0   # deck top at the first abutment, above the creek datum (assumed)
  grade_pct: 1.0    # rising towards the far abutment (assumed)

# The valley under the bridge (assumed shape, chosen so the piers are 30-53 m tall).
terrain:
  - {x_m: -60, z_m: 52.0}
  - {x_m: 0,   z_m: 50.0}
  - {x_m: 40,  z_m: 38.0}
  - {x_m: 98,  z_m: 23.5}
  - {x_m: 170, z_m: 8.0}
  - {x_m: 235, z_m: 4.85}
  - {x_m: 300, z_m: 0.0}    # the creek
  - {x_m: 372, z_m: 3.2}
  - {x_m: 440, z_m: 12.0}
  - {x_m: 509, z_m: 22.6}
  - {x_m: 570, z_m: 45.0}
  - {x_m: 609, z_m: 56.0}
  - {x_m: 670, z_m: 58.0}

inspect:
  faces: [left, right, bottom, top]
  standoff_m:
    girder: 4.5   # as in the paper's flights; the planner moves a sweep that passes too near
                  # the deck's overhang (`bridgeinspect plan` says where and how)
    column: 4.5   # as in the paper's flights
    bottom: 4.5
    top: 5.0      # a little higher over the deck, clear of traffic and lamp posts (assumed)
  sweep_below_top_m: 2.5        # as in the paper
  column_foot_clearance_m: 3.0
  # The default: the camera's usable swath at these standoffs. The 14 m deck is swept in two
  # lanes, the soffit (6.5 m at its widest) in one.
  slab_lane_width_m: 7.0

# Take-off beside the fourth pier's right face, on the ground (z = terrain at x = 509).
launch: {x_m: 509, y_m: -8.5, z_m: 22.6}
