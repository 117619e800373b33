# The held-out four-room house (bench/scenes/four_rooms.yaml) with the settings of
# forget.yaml (the home-v1 preset: the solved guard clearing the memory, the best greedy
# check kept), run once after the generated houses of forget.yaml, over the whole of
# Table A2's budget. Run from the repository's root:
#   taskdecomp experiment --grid docs/results/houses/heldout-forget.yaml --runs-dir runs/houses-stable
title: "The held-out four-room house, the guard clearing the memory, the best check kept"
preset: home-v1
axes:
  scene: [bench/scenes/four_rooms.yaml]
  seed: [1, 2, 3]
