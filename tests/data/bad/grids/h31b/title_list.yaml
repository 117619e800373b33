title: [a, b]
scenes: [medium]
