scenes: [medium]
seeds: [-1]
