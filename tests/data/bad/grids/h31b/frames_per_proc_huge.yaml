scenes: [medium]
settings: {n_steps: 1000000}
