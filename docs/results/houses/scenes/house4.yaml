name: house4-s1
description: generated, 4 rooms, 3 movables, 1 locked, seed 1
map: |
  #############
  #D....#.....#
  #.@.H.#.....#
  #.....A..I..#
  #.....#E....#
  ########B####
  #....F#G....#
  #.....C.....#
  #.....#.....#
  #.....#.....#
  #############
rooms:
  living room: [3, 2]
  kitchen: [9, 2]
  bedroom: [3, 7]
  study: [9, 7]
objects:
  'A': {name: door 1, kind: door, state: open, color: yellow}
  'B': {name: door 2, kind: door, state: locked, color: red}
  'C': {name: door 3, kind: door, state: closed, color: yellow}
  'D': {name: table, kind: support}
  'E': {name: shelf, kind: support}
  'F': {name: desk, kind: support}
  'G': {name: counter, kind: support}
  red key: {kind: key, color: red, on: shelf}
  apple: {kind: movable, color: red, on: table}
  'H': {name: book, kind: movable, color: red}
  'I': {name: cup, kind: movable, color: grey}
agent: {direction: random}
task: {object: apple, support: counter, room: study}
