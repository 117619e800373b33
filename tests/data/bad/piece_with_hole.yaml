# expect: the piece 'B' surrounds this cell
map: |
  ########
  #@BBB..#
  #.B.B..#
  #.BBB..#
  ########
rooms: {bedroom: [1, 1]}
objects:
  B: {name: bed, kind: support}
