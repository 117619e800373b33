scenes: [medium]
settings: {spec: F smell(apple)}
