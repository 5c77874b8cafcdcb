# The paper's five-span bridge again, as the paper's operators would describe it in the field:
# the right face outlined on a side-view photo, in pixels, with a scale. It describes the same
# face as examples/paper-five-span.yaml and produces the same 11 surfaces A..K, up to the
# photo's scale error (bridgeinspect surfaces on both files to compare).
#
# How these pixels were made: not from a real photo but by projecting the model file's
# surfaces onto an ideal side-view camera, then rounding to whole pixels:
#     u = floor(50 + x / 0.12 + 0.5),   v = floor(350 - z / 0.12 + 0.5)
# (0.12 m per pixel; pixel (50, 350) is x = 0 on the ground datum z = 0). Rounding moves each
# corner by at most 0.5 px = 0.06 m in x and in z; that is this file's scale error.
#
# Image coordinates: u to the right, v down, origin at the photo's top-left corner. On a photo
# of the right face, +x runs to the right (the drone faces +y; docs/conventions.md).
format: photo
name: paper-five-span-photo

photo:
  image: paper-five-span-side.png   # for the record only; the file is not read
  width_px: 2000
  height_px: 400
  face: right
  origin_px: [50, 350]   # the pixel at x = 0 m on the datum
  datum_z_m: 0.0         # elevation of origin_px
  face_y_m: -3.0         # where the photographed face is across the bridge (model: -6 m / 2)
  # Scale from one known length: the centre lines of columns A and K at ground level, 225 m
  # apart (equivalently: m_per_px: 0.12).
  known_length: {from_px: [50, 350], to_px: [1925, 350], length_m: 225}

inspect:
  faces: [right]
  standoff_m: 4.5
  sweep_below_top_m: 2.5        # as the model form and the paper
  column_foot_clearance_m: 3.0

launch: {x_m: 225, y_m: -7.5, z_m: 0}

# One outline per surface, corners in order around it (either winding). The order in this
# list does not matter: ids follow the position along the bridge.
surfaces:
  - {kind: column, polygon_px: [[38, 350], [63, 350], [63, 217], [38, 217]]}  # A
  - {kind: girder, polygon_px: [[38, 217], [425, 217], [425, 183], [38, 183]]}  # B
  - {kind: column, polygon_px: [[413, 350], [438, 350], [438, 217], [413, 217]]}  # C
  - {kind: girder, polygon_px: [[425, 217], [800, 217], [800, 183], [425, 183]]}  # D
  - {kind: column, polygon_px: [[788, 350], [813, 350], [813, 217], [788, 217]]}  # E
  - {kind: girder, polygon_px: [[800, 217], [1175, 217], [1175, 183], [800, 183]]}  # F
  - {kind: column, polygon_px: [[1163, 350], [1188, 350], [1188, 217], [1163, 217]]}  # G
  - {kind: girder, polygon_px: [[1175, 217], [1550, 217], [1550, 183], [1175, 183]]}  # H
  - {kind: column, polygon_px: [[1538, 350], [1563, 350], [1563, 217], [1538, 217]]}  # I
  - {kind: girder, polygon_px: [[1550, 217], [1938, 217], [1938, 183], [1550, 183]]}  # J
  - {kind: column, polygon_px: [[1913, 350], [1938, 350], [1938, 217], [1913, 217]]}  # K
