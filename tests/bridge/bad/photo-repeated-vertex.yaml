# expect: :10:32: surfaces[0].polygon_px is not a simple polygon: corner 3 repeats corner 1
format: photo
name: small-photo
photo:
  width_px: 1000
  height_px: 500
  origin_px: [100, 400]
  m_per_px: 0.1
surfaces:
  - {kind: column, polygon_px: [[90, 400], [110, 400], [110, 250], [110, 400]]}
  - {kind: girder, polygon_px: [[90, 250], [500, 250], [500, 200], [90, 200]]}
