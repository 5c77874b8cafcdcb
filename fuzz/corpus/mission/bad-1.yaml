mission:
  control_rate: 5
