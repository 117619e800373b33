# The home-v1 preset (taskdecomp.train.presets): guard.yaml's settings with the memory the undone policy
# wrote cleared when the solved guard puts a policy back (guard_forget), and the run's
# policy the best of its greedy checks, one every 10 updates (eval_interval, keep_best),
# over the whole of Table A2's budget, on every house of the study. A run is guard.yaml's,
# bit for bit, up to the first update undone: the checks take no random numbers. Run from
# the repository's root (finished runs are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/forget.yaml --runs-dir runs/houses-stable
title: "Generated houses: the guard clearing the memory, the best check kept"
preset: home-v1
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
