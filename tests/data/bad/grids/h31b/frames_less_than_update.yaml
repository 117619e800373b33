scenes: [medium]
settings: {frames: 2048, n_envs: 32}
