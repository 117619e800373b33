# The home preset with the drops routed and the critic's own network (separate_critic: the
# critic has convolutions and an LSTM of its own, trained by the value loss, instead of a
# head on the policy's LSTM that the value loss cannot train), over the whole of Table
# A2's budget, on every house of the study. Run from the repository's root (finished runs
# are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/separate.yaml --runs-dir runs/houses-stable
title: "Generated houses: the drops routed, the critic separate"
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
  separate_critic: true
