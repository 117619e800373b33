# loft.yaml: a held-out home (bench/language.py --corpus tests/data/heldout/commands.yaml),
# drawn apart from the grammar's corpus: a kitchen, a lounge and a bathroom; a cup in the
# cabinet, a phone on the sofa, a plate on the counter, a towel on the floor.
name: loft
description: A kitchen, a lounge and a bathroom; a cup in the cabinet, a towel on the floor.
map: |
  ##########
  #@..#....#
  #.C.D..S.#
  #...#....#
  #O..#.R..#
  ##H#######
  #..t.....#
  #.....K..#
  ##########
rooms:
  kitchen: [1, 1]
  lounge: [5, 1]
  bathroom: [1, 6]
objects:
  D: {name: lounge door, kind: door, state: closed}
  H: {name: bathroom door, kind: door, state: open}
  C: {name: counter, kind: support}
  O: {name: oven, kind: container, state: closed}
  S: {name: sofa, kind: support}
  R: {name: shelf, kind: support}
  K: {name: cabinet, kind: container, state: closed}
  t: {name: towel, kind: movable}
  cup: {kind: movable, in: cabinet}
  phone: {kind: movable, on: sofa}
  plate: {kind: movable, on: counter}
  glasses: {kind: movable, on: shelf}
agent: {direction: east}
