# The home preset as it now stands: guard.yaml's settings with the memory the undone policy
# wrote cleared when the solved guard puts a policy back (guard_forget), and the run's
# policy the best of its greedy checks, one every 10 updates (eval_interval, keep_best),
# over the whole of Table A2's budget, on every house of the study. A run is guard.yaml's,
# bit for bit, up to the first update undone: the checks take no random numbers. Run from
# the repository's root (finished runs are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/forget.yaml --runs-dir runs/houses-stable
title: "Generated houses: the guard clearing the memory, the best check kept"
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
  guard_forget: true
  eval_interval: 10
  keep_best: true
