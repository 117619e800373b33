# The home preset and the preset with the drops routed, stopped by the studies' rule
# (success >= 0.9 held for 50 updates), on the houses whose plans put things down and the
# held-out house: the policy a user who stops at the solve gets, evaluated greedy and
# sampled. Each run is the first updates of its whole-budget twin (routed.yaml,
# stable.yaml, heldout*.yaml), the same seed giving the same log. Run from the
# repository's root (finished runs are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/stopped.yaml --runs-dir runs/houses-stable
title: "The drops routed or not, stopped at the solve"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house2.yaml
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house4-two.yaml
    - bench/scenes/four_rooms.yaml
  seed: [1, 2, 3]
settings:
  reward: dense
  frames: 614400
  navigation: true
  keep_paths: true
  observe_kind: true
  observe_route: true
  stop_when_solved: 50
variants:
  - {}
  - {route_drops: true}
