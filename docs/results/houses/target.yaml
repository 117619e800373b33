# The target's direction observed (--observe-target, a point-goal compass) with the
# navigation potential and the ways kept open: the failing runs with the ways kept open end
# their episodes looking for a thing they put down earlier (it lies wherever it was
# dropped); the houses where those runs were slowest. Table A2's budget, stopped once
# success >= 0.9 held for 50 updates. Run from the repository's root (finished runs are
# skipped):
#   taskdecomp experiment --grid docs/results/houses/target.yaml --runs-dir runs/houses
title: "Generated houses: the target observed, the ways kept open"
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
  - {navigation: true, keep_paths: true, observe_target: true}
