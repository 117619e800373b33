scenes: [medium]
variants: [[1]]
