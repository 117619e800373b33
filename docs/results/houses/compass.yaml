# An ablation of train's home preset: the policy told the current sub-task's kind with where
# its target is (the compass, --observe-target) in place of the way to it (--observe-route);
# the navigation potential and the ways kept open as in the preset. Table A2's budget,
# stopped once success >= 0.9 held for 50 updates (the preset itself on these seeds: the
# first updates of stable.yaml's runs, identical). Run from the repository's root (finished
# runs are skipped):
#   taskdecomp experiment --grid docs/results/houses/compass.yaml --runs-dir runs/houses
title: "Generated houses: the sub-task's kind with the compass in place of the route"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house4-two.yaml
    - docs/results/houses/scenes/house8-two.yaml
  seed: [1, 2, 3]
settings: {reward: dense, frames: 614400, stop_when_solved: 50}
variants:
  - {navigation: true, keep_paths: true, observe_kind: true, observe_target: true}
