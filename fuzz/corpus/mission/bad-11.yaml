planning: {solver: magic}
