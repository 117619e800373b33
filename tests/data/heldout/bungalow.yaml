# bungalow.yaml: a held-out home (bench/language.py --corpus tests/data/heldout/commands.yaml):
# a hall, a kitchen, a bedroom and a locked garage; a red cup and a blue cup, the garage key in
# the nightstand, a hammer in the garage.
name: bungalow
description: Hall, kitchen, bedroom and a locked garage; two cups, the garage key in a nightstand.
map: |
  ###########
  #@...#..F.#
  #.T..D....#
  #....#.W..#
  ##E###G####
  #.N..#..H.#
  #..B.#..b.#
  ###########
rooms:
  hall: [1, 1]
  kitchen: [6, 1]
  bedroom: [1, 5]
  garage: [6, 5]
objects:
  D: {name: kitchen door, kind: door, state: open}
  E: {name: bedroom door, kind: door, state: closed}
  G: {name: garage door, kind: door, state: locked, color: green}
  T: {name: table, kind: support}
  F: {name: fridge, kind: container, state: closed}
  W: {name: sink, kind: container, state: open}
  N: {name: nightstand, kind: container, state: closed}
  B: {name: bed, kind: support}
  H: {name: workbench, kind: support}
  b: {name: bin, kind: container, state: open}
  garage key: {kind: key, color: green, in: nightstand}
  red cup: {kind: movable, on: table, color: red}
  blue cup: {kind: movable, in: sink, color: blue}
  hammer: {kind: movable, on: workbench}
  juice: {kind: movable, in: fridge}
  pillow: {kind: movable, on: bed}
agent: {direction: south}
