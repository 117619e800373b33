# The four-room house the issue on learning at the scale of a home keeps apart (the study
# locked, its key in the bedroom's closed drawer, the book on a kitchen shelf, two
# distractors; bench/scenes/four_rooms.yaml), run once with train's home preset after the
# study chose it, over the whole of Table A2's budget. Run from the repository's root:
#   taskdecomp experiment --grid docs/results/houses/heldout.yaml --runs-dir runs/houses-stable
title: "The held-out four-room house, the home preset"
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
