scenes: [medium]
settings: {frames: 4096, n_envs: 32}
