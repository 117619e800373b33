# The held-out four-room house (bench/scenes/four_rooms.yaml) with the settings of
# guard.yaml (the home preset with the drops routed and the solved guard), run once after
# the generated houses of guard.yaml, over the whole of Table A2's budget. Run from the
# repository's root:
#   taskdecomp experiment --grid docs/results/houses/heldout-guard.yaml --runs-dir runs/houses-stable
title: "The held-out four-room house, the drops routed, the solved guard"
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
  solved_hold: 50
  solved_guard: 1.5
