# The default trainer (recurrent-ppo: truncated BPTT through 8 steps, as torch-ac trains the
# paper's policy) on the paper's protocol with its dense reward: Table A2's budget, stopped
# once success >= 0.9 held for 50 updates. The published runs of paper.yaml used
# recurrent-ppo-segment (sb3-contrib's whole-segment RecurrentPPO) with the same settings.
title: "The default trainer (truncated BPTT, recurrence 8) on the paper's protocol"
publish: trainer
preset: paper
axes:
  scene: [easy, medium, hard]
  seed: [1, 2, 3]
settings: {planner: q-learning, reward: dense, frames: 614400, stop_when_solved: 50}
