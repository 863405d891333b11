# expect: needs at least one body
dimension: 2
solver: {end_time: 1.0e-3}
bodies: []
