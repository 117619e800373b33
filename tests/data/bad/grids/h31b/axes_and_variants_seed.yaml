scenes: [medium]
axes: {seed: [1, 2]}
variants: [{}, {seed: 3}]
