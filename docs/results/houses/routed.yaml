# The home preset with the drop routed (route_drops: a thing to put down is carried toward
# the next sub-task's target), over the whole of Table A2's budget on every house of the
# study. Run from the repository's root (finished runs are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/routed.yaml --runs-dir runs/houses-stable
title: "Generated houses: the home preset with the drops routed"
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house8.yaml
    - docs/results/houses/scenes/house2.yaml
    - docs/results/houses/scenes/house4-two.yaml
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
  route_drops: true
