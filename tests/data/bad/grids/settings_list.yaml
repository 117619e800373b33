scenes: [medium]
settings: [frames, 4096]
