# expect: :11:32: surfaces[1].polygon_px is not a simple polygon: edge 0 crosses edge 2 (list the corners in order around the outline)
format: photo
name: small-photo
photo:
  width_px: 1000
  height_px: 500
  origin_px: [100, 400]
  m_per_px: 0.1
surfaces:
  - {kind: column, polygon_px: [[90, 400], [110, 400], [110, 250], [90, 250]]}
  - {kind: girder, polygon_px: [[90, 250], [500, 200], [500, 250], [90, 200]]}
