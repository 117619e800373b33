# Keep the ways open (--keep-paths, ours): the shield also blocks a drop that leaves the target
# of a sub-task still to do out of reach (a key put down in front of the door the agent must
# pass), with the navigation potential, on every house of the study; Table A2's budget,
# stopped once success >= 0.9 held for 50 updates. paths-dense.yaml: the paper's dense reward
# with it, on the three houses whose plans put something on the floor.
# Run from the repository's root (finished runs are skipped):
#   taskdecomp experiment --grid docs/results/houses/paths.yaml --runs-dir runs/houses
title: "Generated houses: keeping the ways open"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house2.yaml
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house4-two.yaml
    - docs/results/houses/scenes/house8.yaml
    - docs/results/houses/scenes/house8-two.yaml
    - docs/results/houses/scenes/house16.yaml
    - docs/results/houses/scenes/house16-two.yaml
  seed: [1, 2, 3]
settings: {reward: dense, frames: 614400, stop_when_solved: 50}
variants:
  - {navigation: true, keep_paths: true}
