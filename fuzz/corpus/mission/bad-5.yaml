vehicle: {preset: cessna}
