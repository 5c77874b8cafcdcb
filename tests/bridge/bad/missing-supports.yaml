# expect: :2:1: missing required field 'supports'
format: model
name: small
girder:
  depth_m: 3
  bottom_width_m: 5
profile:
  start_z_m: 15
