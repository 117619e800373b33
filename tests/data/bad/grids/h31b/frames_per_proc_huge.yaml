scenes: [medium]
settings: {frames_per_proc: 1000000}
