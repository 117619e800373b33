# four_rooms.yaml: a four-room house for the start-up and verify benchmarks: the study is
# locked, its key in a closed drawer in the bedroom, the book on a kitchen shelf, two
# distractors in the way.
name: four-rooms
description: Living room, kitchen, bedroom and a locked study; the key in the bedroom's drawer.
map: |
  #############
  #@....#.....#
  #.T...D..S..#
  #..M..#.....#
  #.....#..N..#
  ###E#########
  #.....#.....#
  #..W..L..K..#
  #.....#.....#
  #############
rooms:
  living room: [1, 1]
  kitchen: [8, 1]
  bedroom: [1, 6]
  study: [8, 6]
objects:
  D: {name: kitchen door, kind: door, state: open, color: yellow}
  E: {name: bedroom door, kind: door, state: closed, color: yellow}
  L: {name: study door, kind: door, state: locked, color: red}
  T: {name: table, kind: support, color: purple}
  S: {name: shelf, kind: support, color: grey}
  K: {name: desk, kind: support, color: purple}
  W: {name: drawer, kind: container, state: closed, color: green}
  M: {name: mug, kind: movable, color: green}
  N: {name: ball, kind: movable, color: blue}
  key: {kind: key, in: drawer, color: red}
  book: {kind: movable, on: shelf, color: blue}
agent: {direction: random}
task: {object: book, support: desk, room: study}
