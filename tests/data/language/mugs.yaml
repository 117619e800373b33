# mugs.yaml: a test flat of two rooms with a blue and a red mug and a red apple: "the red
# one" after "the blue mug" is the red mug, not the apple.
name: mugs
description: A bedroom and a study; two mugs of one name and a red apple.
map: |
  #########
  #@..#...#
  #.B.D.K.#
  #.M.#.N.#
  #.A.#...#
  #########
rooms:
  bedroom: [1, 1]
  study: [5, 1]
objects:
  D: {name: door, kind: door, state: closed, color: yellow}
  B: {name: bed, kind: support, color: purple}
  K: {name: desk, kind: support, color: grey}
  M: {name: blue mug, kind: movable, color: blue}
  N: {name: red mug, kind: movable, color: red}
  A: {name: apple, kind: movable, color: red}
agent: {direction: south}
