wind: [1, 2]
