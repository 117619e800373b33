scenes: [medium]
settings: {learning_rate: .inf}
