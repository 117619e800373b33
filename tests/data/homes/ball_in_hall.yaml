name: hall
description: A ball in the middle of a one-cell-wide hall between the lounge and the kitchen.
map: |
  #############
  #@..#####...#
  #...D.b.E.T.#
  #S..#####...#
  #############
rooms:
  lounge: [1, 1]
  hall: [5, 2]
  kitchen: [9, 1]
objects:
  D: {name: lounge door, kind: door, state: open, color: yellow}
  E: {name: kitchen door, kind: door, state: closed, color: blue}
  S: {name: shelf, kind: support, color: purple}
  T: {name: table, kind: support, color: grey}
  b: {name: ball, kind: movable, color: red}
  cup: {kind: movable, on: shelf, color: green}
task: {object: cup, support: table}
