# house14.yaml: a fourteen-room house for the plan-latency bench (bench/plan_latency.py),
# named and furnished by hand on the 14-room grid of `taskdecomp generate`: two locked
# doors in a chain (the study's key is in the bedroom's nightstand; the pantry's key is in
# the library's cabinet, behind the study), two objectives, things in other rooms.
name: house14
description: Fourteen rooms; the study and the pantry locked, the pantry's key behind the study.
map: |
  #########################
  #.....#.....#.....#Q....#
  #.@...A.....#.....#.....#
  #.....#.....B.....K.....#
  #N....#....O#....P#.....#
  #########C##########L####
  #.....#....S#.....#.....#
  #.....E.....I.....#.....#
  #...b.#.....#.....#.....#
  #....R#.....#T....#.....#
  ##########D##########M###
  #.....#W....#.....#.....#
  #.....#.....#.....#.....#
  #.....F.....J.....#.....#
  #....V#.....#X....#....Y#
  ####H###G################
  #....Z#a....#############
  #.....#.....#############
  #.....#.....#############
  #.....#.....#############
  #########################
rooms:
  entrance hall: [3, 2]
  kitchen: [9, 2]
  bedroom: [15, 2]
  study: [21, 2]
  bathroom: [3, 7]
  living room: [9, 7]
  pantry: [15, 7]
  attic: [21, 7]
  cellar: [3, 12]
  dining room: [9, 12]
  nursery: [15, 12]
  library: [21, 12]
  garage: [3, 17]
  laundry: [9, 17]
objects:
  A: {name: kitchen door, kind: door, state: open, color: yellow}
  B: {name: bedroom door, kind: door, state: closed, color: yellow}
  C: {name: living room door, kind: door, state: closed, color: yellow}
  D: {name: dining room door, kind: door, state: open, color: yellow}
  E: {name: bathroom door, kind: door, state: closed, color: yellow}
  F: {name: cellar door, kind: door, state: closed, color: yellow}
  G: {name: laundry door, kind: door, state: closed, color: yellow}
  H: {name: garage door, kind: door, state: closed, color: yellow}
  I: {name: pantry door, kind: door, state: locked, color: red}
  J: {name: nursery door, kind: door, state: closed, color: yellow}
  K: {name: study door, kind: door, state: locked, color: green}
  L: {name: attic hatch, kind: door, state: closed, color: yellow}
  M: {name: library door, kind: door, state: closed, color: yellow}
  N: {name: coat cupboard, kind: container, state: closed, color: grey}
  O: {name: counter, kind: support, color: grey}
  P: {name: nightstand, kind: container, state: closed, color: purple}
  Q: {name: desk, kind: support, color: purple}
  R: {name: sink, kind: support, color: blue}
  S: {name: sofa, kind: support, color: green}
  T: {name: pantry shelf, kind: support, color: grey}
  V: {name: wine rack, kind: support, color: purple}
  W: {name: dining table, kind: support, color: yellow}
  X: {name: crib, kind: support, color: blue}
  Y: {name: cabinet, kind: container, state: closed, color: grey}
  Z: {name: workbench, kind: support, color: grey}
  a: {name: laundry basket, kind: container, state: open, color: blue}
  green key: {kind: key, color: green, in: nightstand}
  red key: {kind: key, color: red, in: cabinet}
  jar: {kind: movable, color: yellow, on: pantry shelf}
  towel: {kind: movable, color: green, on: sink}
  book: {kind: movable, color: purple, on: sofa}
  teddy bear: {kind: movable, color: red, on: crib}
  b: {name: slipper, kind: movable, color: blue}
  hammer: {kind: movable, color: grey, on: workbench}
agent: {direction: random}
task: [{object: jar, support: dining table, room: dining room}, {object: towel, support: laundry basket, room: laundry}]
