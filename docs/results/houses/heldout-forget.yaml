# The held-out four-room house (bench/scenes/four_rooms.yaml) with the settings of
# forget.yaml (the home preset: the solved guard clearing the memory, the best greedy
# check kept), run once after the generated houses of forget.yaml, over the whole of
# Table A2's budget. Run from the repository's root:
#   taskdecomp experiment --grid docs/results/houses/heldout-forget.yaml --runs-dir runs/houses-stable
title: "The held-out four-room house, the guard clearing the memory, the best check kept"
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
  guard_forget: true
  eval_interval: 10
  keep_best: true
