mission: {control_rate_hz: fast}
