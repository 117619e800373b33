# The home preset with the drops routed and the critic's own network (separate_critic: the
# critic has convolutions and an LSTM of its own, trained by the value loss, instead of a
# head on the policy's LSTM that the value loss cannot train), over the whole of Table
# A2's budget, on house4, where the routed runs fell most (not run further: two of its
# three seeds fall). Run from the repository's root (finished runs are skipped, a killed
# one resumes):
#   taskdecomp experiment --grid docs/results/houses/separate.yaml --runs-dir runs/houses-stable
title: "Generated houses: the drops routed, the critic separate"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
  seed: [1, 2, 3]
settings:
  reward: dense
  frames: 614400
  navigation: true
  keep_paths: true
  observe_kind: true
  observe_route: true
  route_drops: true
  separate_critic: true
