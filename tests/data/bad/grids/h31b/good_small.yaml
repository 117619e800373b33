scenes: [medium]
rewards: [dense]
seeds: [1, 2]
