# apartment.yaml: an eight-room flat drawn by hand for the ordered and constrained benchmark
# (bench/ordered.py). One comes in by the hall; the living room opens on the kitchen, the
# hall, the corridor and the study, which is locked: its key is in the bedside drawer. The
# corridor leads to the bathroom and the two bedrooms. The mug goes in the dishwasher, the
# book from the study's desk on the shelf, the towel in the bathroom cabinet; a sweater, a
# shirt, an umbrella, a plate, the milk, a remote, a notebook and a bag are in the way.
name: apartment
description: Hall, living room, kitchen, corridor, bathroom, two bedrooms and a locked study.
map: |
  ####################
  #BN...#.....C#....W#
  #.....#......#.....#
  #.....#......#.....#
  #.....###b####.....#
  #.....E......G.....#
  #.....#.....U#....A#
  ##########c#########
  #F.K..#S....H#....Y#
  #.....D......#.....#
  #.....#......L.....#
  #Q....#.....T#.....#
  #########h##########
  #######V.....#######
  #######....@.#######
  #######......#######
  ####################
rooms:
  hall: [8, 14]
  living room: [8, 9]
  kitchen: [2, 9]
  corridor: [8, 5]
  bathroom: [8, 2]
  bedroom: [2, 2]
  guest room: [15, 2]
  study: [15, 9]
objects:
  h: {name: hall door, kind: door, state: closed, color: yellow}
  c: {name: corridor door, kind: door, state: open, color: yellow}
  D: {name: kitchen door, kind: door, state: open, color: yellow}
  L: {name: study door, kind: door, state: locked, color: red}
  b: {name: bathroom door, kind: door, state: closed, color: blue}
  E: {name: bedroom door, kind: door, state: closed, color: green}
  G: {name: guest room door, kind: door, state: closed, color: purple}
  V: {name: bench, kind: support, color: grey}
  S: {name: sofa, kind: support, color: blue}
  H: {name: shelf, kind: support, color: grey}
  T: {name: table, kind: support, color: purple}
  F: {name: fridge, kind: container, state: closed, color: blue}
  K: {name: counter, kind: support, color: grey}
  Q: {name: dishwasher, kind: container, state: closed, color: grey}
  C: {name: cabinet, kind: container, state: closed, color: green}
  B: {name: bed, kind: support, color: blue}
  N: {name: bedside drawer, kind: container, state: closed, color: green, aliases: [drawer]}
  W: {name: wardrobe, kind: container, state: closed, color: purple}
  A: {name: armchair, kind: support, color: green}
  Y: {name: desk, kind: support, color: purple}
  U: {name: umbrella, kind: movable, color: blue}
  key: {kind: key, in: bedside drawer, color: red}
  mug: {kind: movable, on: table, color: green}
  remote: {kind: movable, on: sofa, color: grey}
  plate: {kind: movable, on: counter, color: blue}
  milk: {kind: movable, in: fridge, color: grey}
  towel: {kind: movable, on: armchair, color: blue}
  shirt: {kind: movable, in: wardrobe, color: yellow}
  sweater: {kind: movable, on: bed, color: red}
  notebook: {kind: movable, on: desk, color: yellow}
  book: {kind: movable, on: desk, color: blue}
  bag: {kind: movable, on: bench, color: purple}
agent: {direction: random}
task:
  - {object: mug, support: dishwasher, room: kitchen}
  - {object: book, support: shelf, room: living room}
  - {object: towel, support: cabinet, room: bathroom}
