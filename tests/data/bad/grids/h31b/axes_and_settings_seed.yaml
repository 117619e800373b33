scenes: [medium]
axes: {seed: [1, 2]}
settings: {seed: 3}
