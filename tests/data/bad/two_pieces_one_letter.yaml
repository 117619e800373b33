# expect: letter 'S' is drawn in 2 pieces that do not touch
map: |
  ########
  #@S...S#
  #......#
  ########
rooms: {lounge: [1, 1]}
objects:
  S: {name: sofa, kind: support}
