scenes: [medium]
settings: {~: 3}
