# A pilot on generated houses (taskdecomp generate --rooms R --movables 3 --locked 1 --seed 1):
# the paper's dense reward against ours (the navigation potential), Table A2's budget,
# stopped once success >= 0.9 held for 50 updates. Run from the repository's root:
#   taskdecomp experiment --grid docs/results/houses/grid.yaml --runs-dir runs/houses
title: "Generated houses, a pilot: the paper's dense reward and the navigation potential"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house2.yaml
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house4-two.yaml
  seed: [1, 2, 3]
settings: {reward: dense, frames: 614400, stop_when_solved: 50}
variants:
  - {}
  - {navigation: true}
