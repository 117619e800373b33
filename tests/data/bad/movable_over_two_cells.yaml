# expect: a movable covers one cell
map: |
  ########
  #@bb...#
  #......#
  ########
rooms: {lounge: [1, 1]}
objects:
  b: {name: ball, kind: movable}
