# Candidates of learning at the scale of a home: the policy told the current sub-task's
# kind (its verb and whether its target is ahead) with the way to its target (the moves
# nearer to it over the grid as it is, as a home robot's path planner gives) or with where
# the target is (the compass); the navigation potential and the ways kept open under both.
# Table A2's budget, stopped once success >= 0.9 held for 50 updates. Run from the
# repository's root (finished runs are skipped):
#   taskdecomp experiment --grid docs/results/houses/route.yaml --runs-dir runs/houses
title: "Generated houses: the sub-task's kind and the way to its target"
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house4-two.yaml
    - docs/results/houses/scenes/house2.yaml
    - docs/results/houses/scenes/house8-two.yaml
  seed: [1, 2, 3]
settings: {reward: dense, frames: 614400, stop_when_solved: 50}
variants:
  - {navigation: true, keep_paths: true, observe_kind: true, observe_route: true}
  - {navigation: true, keep_paths: true, observe_kind: true, observe_target: true}
