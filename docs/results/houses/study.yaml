# The scaling study on generated houses (taskdecomp generate --rooms R --movables 3
# --locked 1 --seed 1 [--objectives 2]): 2, 4, 8 and 16 rooms, one and two objectives; the
# paper's dense reward, ours (the navigation potential) and sparse; Table A2's budget,
# stopped once success >= 0.9 held for 50 updates; 3 seeds. The pilot's runs (grid.yaml)
# are its first rows. Run from the repository's root (finished runs are skipped):
#   taskdecomp experiment --grid docs/results/houses/study.yaml --runs-dir runs/houses
title: "Generated houses: frames to solve as the house grows"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house2.yaml
    - docs/results/houses/scenes/house4.yaml
    - docs/results/houses/scenes/house4-two.yaml
    - docs/results/houses/scenes/house8.yaml
    - docs/results/houses/scenes/house8-two.yaml
    - docs/results/houses/scenes/house16.yaml
    - docs/results/houses/scenes/house16-two.yaml
  seed: [1, 2, 3]
settings: {reward: dense, frames: 614400, stop_when_solved: 50}
variants:
  - {}
  - {navigation: true}
  - {reward: sparse}
