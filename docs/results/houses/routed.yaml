# The home preset with the drops routed (route_drops: a thing put down to free the hands is
# carried into the room of the next sub-task's target, and put down there), over the whole
# of Table A2's budget, on the houses of the study whose plans put things down (house2,
# house4, house4-two) and house8 as a check: where no plan puts anything down the
# observations are the preset's, and so are the runs, bit for bit. Run from the
# repository's root (finished runs are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/routed.yaml --runs-dir runs/houses-stable
title: "Generated houses: the home preset with the drops routed"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house8.yaml
    - docs/results/houses/scenes/house2.yaml
    - docs/results/houses/scenes/house4-two.yaml
  seed: [1, 2, 3]
settings:
  reward: dense
  frames: 614400
  navigation: true
  keep_paths: true
  observe_kind: true
  observe_route: true
  route_drops: true
