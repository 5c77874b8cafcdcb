# expect: :5:3: photo needs a scale: m_per_px, or known_length {from_px, to_px, length_m}
format: photo
name: small-photo
photo:
  width_px: 1000
  height_px: 500
  origin_px: [100, 400]

surfaces:
  - {kind: column, polygon_px: [[90, 400], [110, 400], [110, 250], [90, 250]]}
  - {kind: girder, polygon_px: [[90, 250], [500, 250], [500, 200], [90, 200]]}
