seeds: [1]
axes: {seed: [1, 2]}
