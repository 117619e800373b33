# The held-out four-room house (bench/scenes/four_rooms.yaml) with the settings of
# routed.yaml (the home preset with the drops routed), run once after the generated houses
# of routed.yaml, over the whole of Table A2's budget. Run from the repository's root:
#   taskdecomp experiment --grid docs/results/houses/heldout-routed.yaml --runs-dir runs/houses-stable
title: "The held-out four-room house, the home preset with the drops routed"
preset: paper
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
