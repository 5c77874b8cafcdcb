wind:
  mean_speed_mps: 400
