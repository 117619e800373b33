# studio.yaml: a test home of three rooms as a newcomer drew it: socks on the floor, a
# drawer and a bed in the bedroom, the milk in the fridge, a book and a key on the table,
# a remote on the sofa.
name: studio
description: A living room, a kitchen and a bedroom; socks on the floor, milk in the fridge.
map: |
  ##########
  #@..#..F.#
  #.S.D..C.#
  #..T#....#
  ##E#######
  #..s...R.#
  #.BB.....#
  ##########
rooms:
  living room: [1, 1]
  kitchen: [5, 1]
  bedroom: [1, 5]
objects:
  D: {name: kitchen door, kind: door, state: open}
  E: {name: bedroom door, kind: door, state: closed}
  S: {name: sofa, kind: support}
  F: {name: fridge, kind: container, state: closed}
  C: {name: counter, kind: support}
  B: {name: bed, kind: support}
  R: {name: drawer, kind: container, state: closed}
  s: {name: socks, kind: movable}
  T: {name: table, kind: support}
  milk: {kind: movable, in: fridge}
  book: {kind: movable, on: table}
  key: {kind: movable, on: table}
  remote: {kind: movable, on: sofa}
  apple: {kind: movable, on: counter}
