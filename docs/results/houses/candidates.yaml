# Candidates of issue 16 on the generated 4-room house of the pilot (grid.yaml): the policy
# told the current sub-task (its index) or where its target is (ahead and to the right, as
# a point-goal compass), with the paper's dense reward and with the navigation potential.
# Table A2's budget, stopped once success >= 0.9 held for 50 updates. Run from the
# repository's root:
#   taskdecomp experiment --grid docs/results/houses/candidates.yaml --runs-dir runs/houses
title: "Generated houses, candidates: the sub-task and its target observed"
preset: paper
axes:
  scene:
    - docs/results/houses/scenes/house4.yaml
  seed: [1, 2, 3]
settings: {reward: dense, frames: 614400, stop_when_solved: 50}
variants:
  - {observe_subtask: true}
  - {navigation: true, observe_subtask: true}
  - {navigation: true, observe_target: true}
