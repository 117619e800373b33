scenes: [medium]
1: [2]
