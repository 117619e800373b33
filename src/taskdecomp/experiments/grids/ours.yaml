# Ours: the paper's dense reward and trainer with the navigation potential, the paper's
# protocol; then trained on past the hold until the greedy policy walks within 10% of verify's
# optimum from every start (checked every 5 updates), or on average over the starts, or with
# a tenth of the learning rate once solved.
title: The paper's protocol, reproduced, the shield measured apart, and ours
publish: .
preset: paper
axes:
  scene: [medium, hard]
  seed: [1, 2, 3]
settings: {planner: q-learning, algorithm: recurrent-ppo-segment, reward: dense, frames: 614400, stop_when_solved: 50, navigation: true}
variants:
  - {}
  - {eval_interval: 5, stop_when_optimal: 1.1}
  - {eval_interval: 5, stop_when_optimal: 1.1, optimal_measure: mean}
  - {eval_interval: 5, stop_when_optimal: 1.1, solved_learning_rate: 0.0001}
