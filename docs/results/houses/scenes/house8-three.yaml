name: house8-s1
description: generated, 8 rooms, 3 movables, 1 locked, seed 1
map: |
  ###################
  #.....#....I#.....#
  #.@...A.....B.....#
  #.....#.....#.....#
  #H....#.....#J....#
  #########C#########
  #.....#L....#.....#
  #.....E...P.G.....#
  #.....#.....#.....#
  #....K#.....#M....#
  ########D##########
  #.....#.....#######
  #.....F.....#######
  #.....#.....#######
  #N....#....O#######
  ###################
rooms:
  living room: [3, 2]
  kitchen: [9, 2]
  bedroom: [15, 2]
  study: [3, 7]
  bathroom: [9, 7]
  hall: [15, 7]
  pantry: [3, 12]
  attic: [9, 12]
objects:
  'A': {name: door 1, kind: door, state: closed, color: yellow}
  'B': {name: door 2, kind: door, state: closed, color: yellow}
  'C': {name: door 3, kind: door, state: closed, color: yellow}
  'D': {name: door 4, kind: door, state: locked, color: red}
  'E': {name: door 5, kind: door, state: closed, color: yellow}
  'F': {name: door 6, kind: door, state: closed, color: yellow}
  'G': {name: door 7, kind: door, state: closed, color: yellow}
  'H': {name: table, kind: support}
  'I': {name: fridge, kind: container, state: closed}
  'J': {name: shelf, kind: support}
  'K': {name: desk, kind: support}
  'L': {name: counter, kind: support}
  'M': {name: drawer, kind: container, state: closed}
  'N': {name: box, kind: container, state: closed}
  'O': {name: bench, kind: support}
  red key: {kind: key, color: red, on: counter}
  apple: {kind: movable, color: grey, on: desk}
  'P': {name: book, kind: movable, color: blue}
  cup: {kind: movable, color: purple, on: bench}
agent: {direction: random}
task: [{object: apple, support: drawer, room: hall}, {object: book, support: desk, room: study}, {object: cup, support: counter, room: bathroom}]
