# The key of the kitchen door lies in the kitchen: no plan can unlock it.
map: |
  #######
  #@..#F#
  #...#.#
  #...L.#
  #.T.#K#
  #######
rooms: {living room: [1, 1], kitchen: [5, 1]}
objects:
  F: {name: fridge, kind: container}
  T: {name: table, kind: support}
  L: {name: door, kind: door, state: locked}
  K: {name: key, kind: key}
  apple: {kind: movable, in: fridge}
