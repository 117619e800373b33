# accept: 5x5  rooms: living room
# easy.yaml: the paper's easy scene (its Figure 4A): one room, the apple on the floor.
name: easy
map: |
  #####
  #@.A#
  #...#
  #T..#
  #####
rooms:
  living room: [1, 1]
objects:
  A: {name: apple, kind: movable, color: red}
  T: {name: table, kind: support, color: purple}
agent: {direction: random}
task: {object: apple, support: table, room: living room}
