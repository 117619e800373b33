# Trained the whole budget, never stopped: what the policy learns after the solve point (the
# paper's dense reward, ours, and ours with PPO on the sub-task index).
title: "Trained the whole budget: the paper's dense reward and ours, never stopped"
publish: long
preset: paper
axes:
  scene: [medium, hard]
  seed: [1, 2, 3]
settings: {planner: q-learning, algorithm: recurrent-ppo-segment, reward: dense, frames: 614400, stop_when_solved: 0}
variants:
  - {}
  - {navigation: true}
  - {navigation: true, algorithm: ppo, observe_subtask: true}
