# Tasks with time on the bundled scenes: an ordered task, one with a constraint, one with
# both; the dense reward (Algorithm 1 on the product plan's sub-tasks, the shield keeping the
# constraint) against the sparse one (no shield: breaking the constraint ends the episode).
# Table A2's budget, stopped once success >= 0.9 held for 50 updates.
title: "Tasks with time: ordered, with a constraint, both; dense vs sparse"
publish: temporal
preset: paper
axes:
  reward: [dense, sparse]
  seed: [1, 2, 3]
settings: {frames: 614400, stop_when_solved: 50}
variants:
  # first put the key on the table, then the apple (the order the paper's plan takes anyway)
  - {scene: hard, spec: "F(on(key, table) & F(on(apple, table) & at(living room)))"}
  # first put the apple on the table, then the key in the fridge (a longer plan: the key is
  # dropped to take the apple, and fetched again)
  - {scene: hard, spec: "F(on(apple, table) & F(in(key, fridge) & at(kitchen)))"}
  # put the apple on the table without closing the door (once open, it stays open)
  - {scene: medium, spec: "F(on(apple, table) & at(living room)) & G(open(door) -> G open(door))"}
  # first the key on the table, then the apple, without closing the fridge
  - scene: hard
    spec: "F(on(key, table) & F(on(apple, table) & at(living room))) & G(open(fridge) -> G open(fridge))"
