scenes: [medium]
settings: {frames: 2048, procs: 32}
