# The shield measured apart: each reward with the shield it does not take by default, and
# potential-based shaping both ways; the paper's protocol otherwise.
title: The paper's protocol, reproduced, the shield measured apart, and ours
publish: .
preset: paper
axes:
  scene: [medium, hard]
  seed: [1, 2, 3]
settings: {planner: q-learning, algorithm: recurrent-ppo-segment, frames: 614400, stop_when_solved: 50}
variants:
  - {reward: dense, shield: false}
  - {reward: sparse, shield: true}
  - {reward: potential}
  - {reward: potential, shield: true}
