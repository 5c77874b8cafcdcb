# expect: :11:56: surfaces[1].polygon_px[2] = [1500, 200] lies outside the 1000 x 500 px photo
format: photo
name: small-photo
photo:
  width_px: 1000
  height_px: 500
  origin_px: [100, 400]
  m_per_px: 0.1
surfaces:
  - {kind: column, polygon_px: [[90, 400], [110, 400], [110, 250], [90, 250]]}
  - {kind: girder, polygon_px: [[90, 250], [500, 250], [1500, 200], [90, 200]]}
