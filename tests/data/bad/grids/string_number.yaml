scenes: [medium]
settings: {frames: many}
