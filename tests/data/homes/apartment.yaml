# A flat as its owner would draw it: a hallway with four doors on its north side and one on
# its south, a bed and a sofa over two cells each, a kitchen counter over two, the study
# locked with its key in the bedside drawer under a sweater, a remote on the book.
name: apartment
description: Seven rooms off one hallway; the study is locked, its key under a sweater.
map: |
  ######################
  #...n#....#....#.....#
  #.BB.#.WW.#.m..#..k..#
  #....#....#....#.....#
  ##A#####E####H####L###
  #@...................#
  ######G###############
  #.SS.....#...........#
  #........K......CC...#
  #..T.....#...F.......#
  ######################
rooms:
  bedroom: [1, 1]
  guest room: [6, 1]
  bathroom: [11, 1]
  study: [16, 1]
  hallway: [1, 5]
  living room: [1, 7]
  kitchen: [10, 7]
objects:
  A: {name: bedroom door, kind: door, state: open}
  E: {name: guest room door, kind: door, state: closed}
  H: {name: bathroom door, kind: door, state: closed}
  L: {name: study door, kind: door, state: locked, color: green}
  G: {name: living room door, kind: door, state: open}
  K: {name: kitchen door, kind: door, state: closed}
  B: {name: bed, kind: support}
  n: {name: bedside drawer, kind: container, state: closed}
  W: {name: wardrobe, kind: container, state: closed}
  m: {name: laundry basket, kind: container, state: open}
  k: {name: desk, kind: support}
  S: {name: sofa, kind: support}
  T: {name: table, kind: support}
  C: {name: counter, kind: support}
  F: {name: fridge, kind: container, state: closed}
  study key: {kind: key, color: green, in: bedside drawer}
  sweater: {kind: movable, in: bedside drawer}
  book: {kind: movable, on: sofa}
  remote: {kind: movable, on: sofa}
  mug: {kind: movable, on: counter}
  notebook: {kind: movable, on: desk}
  apple: {kind: movable, in: fridge}
agent: {direction: random}
task:
  - {object: notebook, support: table, room: living room}
  - {object: book, support: bed, room: bedroom}
