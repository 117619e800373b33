scenes: [medium]
~: [2]
