name: house16-s1
description: generated, 16 rooms, 3 movables, 1 locked, seed 1
map: |
  #########################
  #.....#.....#.....#S....#
  #.@...A.....#.....K.....#
  #.....#.....B.....#.....#
  #....P#Q....#R....#.....#
  ########C###########M####
  #.....#U....#.....#.....#
  #.....E.....#.....#.....#
  #.....#.....I.....#.....#
  #....T#.....#V....#....W#
  ##########D###########N##
  #....X#Y....#....Z#.....#
  #.....#.....J.....#.....#
  #.....F.....#.....#.....#
  #.....#.....#.....#a....#
  ##H######G###############
  #.....#.....#d....#....e#
  #.....#.....#.....#.....#
  #.....#.....L.....O.....#
  #b....#c....#.....#.....#
  #########################
rooms:
  living room: [3, 2]
  kitchen: [9, 2]
  bedroom: [15, 2]
  study: [21, 2]
  bathroom: [3, 7]
  hall: [9, 7]
  pantry: [15, 7]
  attic: [21, 7]
  cellar: [3, 12]
  office: [9, 12]
  nursery: [15, 12]
  library: [21, 12]
  garage: [3, 17]
  laundry: [9, 17]
  porch: [15, 17]
  den: [21, 17]
objects:
  'A': {name: door 1, kind: door, state: closed, color: yellow}
  'B': {name: door 2, kind: door, state: closed, color: yellow}
  'C': {name: door 3, kind: door, state: closed, color: yellow}
  'D': {name: door 4, kind: door, state: closed, color: yellow}
  'E': {name: door 5, kind: door, state: closed, color: yellow}
  'F': {name: door 6, kind: door, state: closed, color: yellow}
  'G': {name: door 7, kind: door, state: closed, color: yellow}
  'H': {name: door 8, kind: door, state: closed, color: yellow}
  'I': {name: door 9, kind: door, state: closed, color: yellow}
  'J': {name: door 10, kind: door, state: closed, color: yellow}
  'K': {name: door 11, kind: door, state: closed, color: yellow}
  'L': {name: door 12, kind: door, state: closed, color: yellow}
  'M': {name: door 13, kind: door, state: open, color: yellow}
  'N': {name: door 14, kind: door, state: open, color: yellow}
  'O': {name: door 15, kind: door, state: locked, color: red}
  'P': {name: table, kind: support}
  'Q': {name: shelf, kind: support}
  'R': {name: desk, kind: support}
  'S': {name: fridge, kind: container, state: closed}
  'T': {name: counter, kind: support}
  'U': {name: drawer, kind: container, state: closed}
  'V': {name: bench, kind: support}
  'W': {name: stand, kind: support}
  'X': {name: table 2, kind: support}
  'Y': {name: shelf 2, kind: support}
  'Z': {name: desk 2, kind: support}
  'a': {name: counter 2, kind: support}
  'b': {name: bench 2, kind: support}
  'c': {name: stand 2, kind: support}
  'd': {name: table 3, kind: support}
  'e': {name: box, kind: container, state: closed}
  red key: {kind: key, color: red, on: table 2}
  apple: {kind: movable, color: yellow, on: bench}
  book: {kind: movable, color: purple, on: shelf}
  cup: {kind: movable, color: purple, on: counter 2}
agent: {direction: random}
task: {object: apple, support: desk 2, room: nursery}
