# expect: rooms.kitchen.alias: unknown field. Did you mean 'aliases'?
map: |
  #####
  #@.F#
  #...#
  #####
rooms:
  kitchen: {cell: [1, 1], alias: [galley]}
objects:
  F: {name: fridge, kind: container}
  apple: {kind: movable, in: fridge}
