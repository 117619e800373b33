# A house of three objectives, left out of the study's tuning and run once after the
# forget.yaml grid (taskdecomp generate --rooms 8 --movables 3 --locked 1 --objectives 3
# --seed 1): a plan of 25 commands, 14 sub-tasks, verify's optimum 118-120 actions, longer
# than any house of the study. The home preset (forget.yaml's settings, the whole budget)
# beside the paper's dense reward (Algorithm 1 with the shield, the study's stop once
# success >= 0.9 held for 50 updates); 3 seeds. Run from the repository's root (finished
# runs are skipped, a killed one resumes):
#   taskdecomp experiment --grid docs/results/houses/three.yaml --runs-dir runs/houses-stable
title: "A house of three objectives: the home preset and the paper's dense reward"
axes:
  scene: [docs/results/houses/scenes/house8-three.yaml]
  seed: [1, 2, 3]
variants:
  - {preset: home-v1}
  - {preset: paper, stop_when_solved: 50}
