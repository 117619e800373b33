# The home preset with the drops routed and the solved guard (solved_hold 50, solved_guard
# 1.5: once success has held 0.9 for 50 updates, an update whose next rollout has 1.5
# times the frames per ended episode of the median of the last 10 rollouts that passed, or
# success under 0.9, is undone), over the whole of Table A2's budget, on every house of
# the study. A run is routed.yaml's, bit for bit, up to the first update undone. Run from
# the repository's root (finished runs are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/guard.yaml --runs-dir runs/houses-stable
title: "Generated houses: the drops routed, the solved guard"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house2.yaml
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
  route_drops: true
  solved_hold: 50
  solved_guard: 1.5
