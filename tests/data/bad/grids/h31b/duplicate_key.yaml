scenes: [medium]
settings: {frames: 614400}
settings: {frames: 2048}
