# A house of fourteen rooms as its owner would draw it: a long hallway with five doors on its
# north side and three on its south, a bed over 2x2 cells, a bunk bed, a sofa and a counter
# over three, a dining table over 2x2; the office is locked (its key in the bedside drawer,
# under a sweater), and the garage's key is in the office's desk drawer: two locks in a chain.
name: house14
description: Fourteen rooms off one hallway; two locked doors in a chain, keys in drawers.
map: |
  ###############################
  #...N#..T.#....#R..K.#....#.X.#
  #.BB.#....#.QQ.#.....#....f...#
  #.BB.#....#....#.....#..W.#...#
  #....#....#....#.....#....#...#
  ##a####b####c#####d####e#######
  #@............................#
  #####g#########h#########i#####
  #.......U.#.........#.CCC.....#
  #.........j...DD....#.........#
  #.SSS.....#...DD....k.........#
  #.........#.........#.......F.#
  ###l###########n#########o#####
  #....#....#.........#......Y..#
  #....m....#.........#.........#
  #.H..#..P.#.M.......#.........#
  ###############################
rooms:
  bedroom: [1, 1]
  bathroom: [6, 1]
  kids room: [11, 1]
  office: [16, 2]
  garage: [22, 1]
  workshop: [27, 2]
  hallway: [2, 6]
  living room: [1, 8]
  dining room: [11, 8]
  kitchen: [21, 8]
  closet: [1, 13]
  porch: [6, 13]
  laundry: [11, 13]
  pantry: [21, 13]
objects:
  a: {name: bedroom door, kind: door, state: open}
  b: {name: bathroom door, kind: door, state: closed}
  c: {name: kids room door, kind: door, state: closed}
  d: {name: office door, kind: door, state: locked, color: yellow}
  e: {name: garage door, kind: door, state: locked, color: green}
  f: {name: workshop door, kind: door, state: closed}
  g: {name: living room door, kind: door, state: open}
  h: {name: dining room door, kind: door, state: open}
  i: {name: kitchen door, kind: door, state: closed}
  j: {name: sliding door, kind: door, state: closed}
  k: {name: serving door, kind: door, state: closed}
  l: {name: closet door, kind: door, state: closed}
  m: {name: porch door, kind: door, state: closed}
  n: {name: laundry door, kind: door, state: closed}
  o: {name: pantry door, kind: door, state: closed}
  B: {name: bed, kind: support}
  N: {name: bedside drawer, kind: container, state: closed}
  T: {name: towel rack, kind: support}
  Q: {name: bunk bed, kind: support}
  R: {name: desk drawer, kind: container, state: closed}
  K: {name: desk, kind: support}
  W: {name: workbench, kind: support}
  X: {name: toolbox, kind: container, state: closed}
  S: {name: sofa, kind: support}
  U: {name: bookshelf, kind: support}
  D: {name: dining table, kind: support}
  C: {name: counter, kind: support}
  F: {name: fridge, kind: container, state: closed}
  H: {name: coat hook, kind: support}
  P: {name: plant stand, kind: support}
  M: {name: washing machine, kind: container, state: closed}
  Y: {name: pantry shelf, kind: support}
  office key: {kind: key, color: yellow, in: bedside drawer}
  sweater: {kind: movable, in: bedside drawer}
  garage key: {kind: key, color: green, in: desk drawer}
  hammer: {kind: movable, in: toolbox}
  book: {kind: movable, on: sofa}
  remote: {kind: movable, on: sofa}
  mug: {kind: movable, on: counter}
  apple: {kind: movable, in: fridge}
  towel: {kind: movable, on: towel rack}
  teddy: {kind: movable, on: bunk bed}
agent: {direction: random}
task: {object: hammer, support: bookshelf, room: living room}
