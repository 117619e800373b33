# The sub-task's kind and the way to its target (the candidate of route.yaml) with a shorter
# episode limit (400 steps, 4.8 to 12 times these houses' optima, where Table A2 has 1000),
# and with PPO without memory (the kind and the route make the task nearly Markov). Table
# A2's budget otherwise, stopped once success >= 0.9 held for 50 updates. Run from the
# repository's root (finished runs are skipped):
#   taskdecomp experiment --grid docs/results/houses/route-more.yaml --runs-dir runs/houses
title: "Generated houses: the kind and the route, a shorter limit or no memory"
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
variants:
  - {max_steps: 400}
  - {algorithm: ppo}
