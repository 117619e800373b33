# A shorter episode limit with the navigation potential and the ways kept open: 400 steps
# (4.8 to 13 times the optimum of these houses) where Table A2's runs have 1000, so that
# the hopeless episodes of the first updates end sooner; the houses where the runs with the
# ways kept open were slowest. Table A2's budget otherwise, stopped once success >= 0.9 held
# for 50 updates. Run from the repository's root (finished runs are skipped):
#   taskdecomp experiment --grid docs/results/houses/limit.yaml --runs-dir runs/houses
title: "Generated houses: a shorter episode limit"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house2.yaml
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house4-two.yaml
    - docs/results/houses/scenes/house8-two.yaml
  seed: [1, 2, 3]
settings: {reward: dense, frames: 614400, stop_when_solved: 50}
variants:
  - {navigation: true, keep_paths: true, max_steps: 400}
