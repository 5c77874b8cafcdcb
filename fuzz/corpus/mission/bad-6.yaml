lidars:
  horizontal: {range_min_m: 5, range_max_m: 1}
