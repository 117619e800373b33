# The home preset with a tenth of the learning rate once success has held 0.9 for 50
# updates (solved_learning_rate, solved_hold), over the whole of Table A2's budget, on the
# houses of the study whose plans put nothing down (house8, house8-two, house16,
# house16-two), where route_drops changes nothing (routed.yaml's house8 runs are the
# preset's, bit for bit): the preset's runs up to the hold, and the lower rate after it.
# Run from the repository's root (finished runs are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/slr.yaml --runs-dir runs/houses-stable
title: "Generated houses: the learning rate lowered once solved"
preset: paper
axes:
  scene:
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
  route_drops: true
  solved_learning_rate: 0.0001
  solved_hold: 50
