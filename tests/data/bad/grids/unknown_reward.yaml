scenes: [medium]
rewards: [shaped]
