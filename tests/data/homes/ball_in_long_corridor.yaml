name: long corridor
description: A ball in a one-cell-wide corridor running south from the study to the bedroom.
map: |
  #######
  #@..K.#
  #.....#
  ###D###
  ###.###
  ###b###
  ###.###
  ###E###
  #.....#
  #..B..#
  #######
rooms:
  study: [1, 1]
  corridor: [3, 4]
  bedroom: [1, 8]
objects:
  D: {name: study door, kind: door, state: open, color: yellow}
  E: {name: bedroom door, kind: door, state: open, color: blue}
  K: {name: desk, kind: support, color: purple}
  B: {name: bed, kind: support, color: grey}
  b: {name: ball, kind: movable, color: red}
  book: {kind: movable, on: desk, color: green}
task: {object: book, support: bed}
