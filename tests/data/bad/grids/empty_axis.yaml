scenes: [medium]
seeds: []
