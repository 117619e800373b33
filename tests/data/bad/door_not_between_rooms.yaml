# expect: is not between two rooms
map: |
  ######
  #@...#
  #..D.#
  #.T..#
  ######
rooms: {hall: [1, 1]}
objects:
  D: {name: door, kind: door}
  T: {name: table, kind: support}
  apple: {kind: movable, on: table}
