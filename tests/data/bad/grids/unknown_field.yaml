scenes: [medium]
seedz: [1]
