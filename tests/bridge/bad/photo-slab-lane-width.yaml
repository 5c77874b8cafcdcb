# expect: :14:22: inspect.slab_lane_width_m has no effect in the photo form, which has no soffit or deck surfaces: remove it
format: photo
name: small-photo
photo:
  width_px: 1000
  height_px: 500
  origin_px: [100, 400]
  m_per_px: 0.1
surfaces:
  - {kind: column, polygon_px: [[90, 400], [110, 400], [110, 250], [90, 250]]}
  - {kind: girder, polygon_px: [[90, 250], [500, 250], [500, 200], [90, 200]]}
inspect:
  faces: [right]
  slab_lane_width_m: 7
