# The paper's protocol: its three scenes, its dense and sparse rewards (each with the shield
# it takes: dense on, sparse off), Table A2's budget, stopped once success >= 0.9 held for 50
# updates.
title: The paper's protocol, reproduced, the shield measured apart, and ours
publish: .
preset: paper
axes:
  scene: [easy, medium, hard]
  reward: [dense, sparse]
  seed: [1, 2, 3]
settings: {planner: q-learning, algorithm: recurrent-ppo-segment, frames: 614400, stop_when_solved: 50}
