sim: {physics_rate_hz: .nan}
