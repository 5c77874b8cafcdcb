control: {standoff_m: 30}
