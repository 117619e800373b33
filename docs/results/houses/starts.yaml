# A candidate of issue 16 on the pilot's 4-room house: half the episodes start part-way
# along the plan (--plan-starts 0.5, a reverse curriculum over the sub-tasks), with the
# paper's dense reward and with the navigation potential. Table A2's budget, stopped once
# success >= 0.9 (episodes from the scene's start only) held for 50 updates. Run from the
# repository's root:
#   taskdecomp experiment --grid docs/results/houses/starts.yaml --runs-dir runs/houses
title: "Generated houses, a candidate: episodes started along the plan"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
  seed: [1, 2, 3]
settings: {reward: dense, frames: 614400, stop_when_solved: 50}
variants:
  - {plan_starts: 0.5}
  - {navigation: true, plan_starts: 0.5}
