scenes: [medium]
seeds: [one]
