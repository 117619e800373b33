name: house2-s1
description: generated, 2 rooms, 3 movables, 1 locked, seed 1
map: |
  #############
  #.....#.....#
  #.@...#.....#
  #...E.A..D..#
  #....B#....C#
  #############
rooms:
  living room: [3, 2]
  kitchen: [9, 2]
objects:
  'A': {name: door 1, kind: door, state: locked, color: red}
  'B': {name: table, kind: support}
  'C': {name: shelf, kind: support}
  red key: {kind: key, color: red, on: table}
  apple: {kind: movable, color: red, on: shelf}
  'D': {name: book, kind: movable, color: red}
  'E': {name: cup, kind: movable, color: yellow}
agent: {direction: random}
task: {object: apple, support: table, room: living room}
