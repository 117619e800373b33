# The recommended variant (train's home preset: the paper's dense reward and shield with the
# navigation potential, the ways kept open, the sub-task's kind and the route observed) over
# the whole of Table A2's budget on every house of the study, so that a fall below 0.9
# success after the solve would show. Run from the repository's root (finished runs are
# skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/stable.yaml --runs-dir runs/houses-stable
title: "Generated houses: the home preset over the whole budget"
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
settings:
  reward: dense
  frames: 614400
  navigation: true
  keep_paths: true
  observe_kind: true
  observe_route: true
