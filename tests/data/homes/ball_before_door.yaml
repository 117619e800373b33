name: corridor
description: A ball in the narrow passage between the lounge and the kitchen.
map: |
  ###########
  #@..#.#...#
  #...DbE.T.#
  #S..#.#...#
  ###########
rooms:
  lounge: [1, 1]
  passage: [5, 1]
  kitchen: [7, 1]
objects:
  D: {name: lounge door, kind: door, state: open, color: yellow}
  E: {name: kitchen door, kind: door, state: closed, color: blue}
  S: {name: shelf, kind: support, color: purple}
  T: {name: table, kind: support, color: grey}
  b: {name: ball, kind: movable, color: red}
  cup: {kind: movable, on: shelf, color: green}
task: {object: cup, support: table}
