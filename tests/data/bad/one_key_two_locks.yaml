# expect: a key matches one lock
map: |
  #########
  #@..a.#.#
  #.T.#.b.#
  #...#.#.#
  #########
rooms: {hall: [1, 1], porch: [5, 1], study: [7, 1]}
objects:
  T: {name: table, kind: support}
  a: {name: door a, kind: door, state: locked, color: red}
  b: {name: door b, kind: door, state: locked, color: red}
  key: {kind: key, color: red, on: table}
  apple: {kind: movable, on: table}
