# A bedroom with two doors from the hall; the bed is pushed against the first one.
# The bedroom door is a wall to the robot (no agent passes it): it goes in by the back door.
map: |
  #########
  #@...#..#
  #....DB.#
  #.T..#B.#
  #....E..#
  #########
rooms: {hall: [1, 1], bedroom: [6, 1]}
objects:
  T: {name: table, kind: support}
  D: {name: bedroom door, kind: door}
  E: {name: back door, kind: door}
  B: {name: bed, kind: support}
  pillow: {kind: movable, on: bed}
task: {object: pillow, support: table}
