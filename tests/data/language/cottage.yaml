# cottage.yaml: a test cottage of three rooms, a locked study and its key in a drawer; two
# mugs of one name, a book on a shelf.
name: cottage
description: Hall, bedroom and a locked study; the key in the bedroom's drawer.
map: |
  #########
  #@..#..S#
  #.K.D..W#
  #.M.#...#
  ##L######
  #...N...#
  #.....B.#
  #########
rooms:
  hall: [1, 1]
  bedroom: [5, 1]
  study: {cell: [1, 5], aliases: [office]}
objects:
  D: {name: bedroom door, kind: door, state: closed, color: yellow}
  L: {name: study door, kind: door, state: locked, color: red}
  K: {name: desk, kind: support, color: purple}
  B: {name: bookcase, kind: support, color: purple}
  S: {name: shelf, kind: support, color: grey}
  W: {name: drawer, kind: container, state: closed, color: green, aliases: [dresser]}
  M: {name: green mug, kind: movable, color: green}
  N: {name: yellow mug, kind: movable, color: yellow}
  key: {kind: key, in: drawer, color: red}
  book: {kind: movable, on: shelf, color: blue}
agent: {direction: south}
task: {object: book, support: desk, room: hall}
