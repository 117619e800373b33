# The home preset with the drops routed (routed.yaml) and SB3's target KL: an update's
# epochs end once the KL to the policy before it passes 1.5 x 0.05. In the routed runs the
# falls after the solve came a few updates after an update whose KL (train/approx_kl in the
# run's tensorboard log) was 0.1-0.27, ten times the median, the policy's entropy near 0.
# On house2 and house4, whose plans put things down, and house8, whose seed 2 falls in the
# preset at 327.7k, the same seeds. Run from the repository's root (finished runs are
# skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/kl.yaml --runs-dir runs/houses-stable
title: "Generated houses: the drops routed, with a target KL"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house8.yaml
    - docs/results/houses/scenes/house2.yaml
  seed: [1, 2, 3]
settings:
  reward: dense
  frames: 614400
  navigation: true
  keep_paths: true
  observe_kind: true
  observe_route: true
  route_drops: true
  target_kl: 0.05
