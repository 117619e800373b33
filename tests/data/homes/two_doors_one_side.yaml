# Two doors on the east side of one room: the room is cut into two zones (once refused).
map: |
  #######
  #@..#.#
  #...a.#
  #...#.#
  #...b.#
  #.T.#.#
  #######
rooms: {hall: [1, 1], kitchen: [5, 1]}
objects:
  T: {name: table, kind: support}
  a: {name: door a, kind: door}
  b: {name: door b, kind: door}
  apple: {kind: movable, on: table}
