scenes: [medium]
  rewards: [dense
