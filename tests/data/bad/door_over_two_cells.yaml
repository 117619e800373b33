# expect: a door covers one cell
map: |
  #######
  #@.#..#
  #..D..#
  #..D..#
  #######
rooms: {hall: [1, 1], kitchen: [4, 1]}
objects:
  D: {name: door, kind: door}
