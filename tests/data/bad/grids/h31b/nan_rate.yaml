scenes: [medium]
settings: {learning_rate: .nan}
