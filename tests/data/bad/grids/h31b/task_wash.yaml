scenes: [medium]
settings: {task: wash the apple}
