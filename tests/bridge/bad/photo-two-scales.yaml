# expect: :5:3: photo gives both m_per_px and known_length: give one
format: photo
name: small-photo
photo:
  width_px: 1000
  height_px: 500
  origin_px: [100, 400]
  m_per_px: 0.1
  known_length: {from_px: [0, 0], to_px: [100, 0], length_m: 10}
surfaces:
  - {kind: column, polygon_px: [[90, 400], [110, 400], [110, 250], [90, 250]]}
  - {kind: girder, polygon_px: [[90, 250], [500, 250], [500, 200], [90, 200]]}
