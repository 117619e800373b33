scenes: [medium]
settings: {learning_rate: -1}
