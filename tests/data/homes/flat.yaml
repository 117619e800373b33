# A flat as its owner would draw it: a hallway with four doors on its south side, a sofa
# and a bed over two cells, the storeroom locked with its key in the study's desk drawer,
# the study locked too with its key in the hallway's cupboard, and a ball left in the only
# gap between the sofa and the armchair, on the way to the bookshelf.
name: flat
description: Five rooms off one hallway; two locks in a chain, a ball in the only gap.
map: |
  ##################
  #@...............#
  #....c...........#
  ##a####b###d###e##
  #....#...#..k#...#
  #SSoA#.BB#...#.X.#
  #H...#...#.w.#...#
  ##################
rooms:
  hallway: [1, 1]
  living room: [1, 4]
  bedroom: [6, 4]
  study: [10, 4]
  storeroom: [14, 4]
objects:
  a: {name: living room door, kind: door, state: open}
  b: {name: bedroom door, kind: door, state: closed}
  d: {name: study door, kind: door, state: locked, color: red}
  e: {name: storeroom door, kind: door, state: locked, color: blue}
  c: {name: cupboard, kind: container, state: closed}
  S: {name: sofa, kind: support}
  A: {name: armchair, kind: support}
  H: {name: bookshelf, kind: support}
  B: {name: bed, kind: support}
  k: {name: desk, kind: support}
  w: {name: desk drawer, kind: container, state: closed}
  X: {name: shelf, kind: support}
  o: {name: ball, kind: movable}
  red key: {kind: key, color: red, in: cupboard}
  blue key: {kind: key, color: blue, in: desk drawer}
  lamp: {kind: movable, on: shelf}
  book: {kind: movable, on: sofa}
  pillow: {kind: movable, on: sofa}
task:
  - {object: lamp, support: bookshelf, room: living room}
