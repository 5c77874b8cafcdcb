mission: {a: [
