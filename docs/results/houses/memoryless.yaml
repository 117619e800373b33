# Train's home preset (the paper's dense reward and shield, the navigation potential, the
# ways kept open, the sub-task's kind and the route observed) with PPO without memory: the
# kind and the route make the task nearly Markov, and PPO steps faster. Table A2's budget
# otherwise, stopped once success >= 0.9 held for 50 updates. Run from the repository's
# root (finished runs are skipped):
#   taskdecomp experiment --grid docs/results/houses/memoryless.yaml --runs-dir runs/houses
title: "Generated houses: the home preset without memory"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house4-two.yaml
    - docs/results/houses/scenes/house8-two.yaml
  seed: [1, 2, 3]
settings:
  reward: dense
  frames: 614400
  stop_when_solved: 50
  navigation: true
  keep_paths: true
  observe_kind: true
  observe_route: true
  algorithm: ppo
