scenes: [medium]
settings: {frames: 1e6}
