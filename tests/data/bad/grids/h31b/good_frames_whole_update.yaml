scenes: [medium]
settings: {frames: 4096, procs: 32}
