# The held-out four-room house (bench/scenes/four_rooms.yaml) with the settings of
# drops.yaml (the home preset, the drop routed, a tenth of the learning rate once success
# has held 0.9 for 50 updates), run once after the generated houses of drops.yaml, over the
# whole of Table A2's budget. Run from the repository's root:
#   taskdecomp experiment --grid docs/results/houses/heldout-drops.yaml --runs-dir runs/houses-stable
title: "The held-out four-room house, drops routed, the learning rate lowered once solved"
axes:
  scene: [bench/scenes/four_rooms.yaml]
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
