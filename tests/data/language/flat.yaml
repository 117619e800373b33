# flat.yaml: a test flat with two balls and two tables, for commands that must pick one
# object among several of one name; aliases for the fridge and the living room.
name: flat
description: A living room and a kitchen; two balls, two tables, a box and a fridge.
map: |
  ########
  #@..#.F#
  #.C.#..#
  #...D..#
  #.B.#.T#
  ########
rooms:
  living room: {cell: [1, 1], aliases: [lounge]}
  kitchen: [5, 1]
objects:
  D: {name: door, kind: door, state: closed, color: yellow}
  F: {name: fridge, kind: container, state: closed, color: blue, aliases: [refrigerator]}
  C: {name: coffee table, kind: support, color: purple}
  T: {name: dining table, kind: support, color: grey}
  B: {name: box, kind: container, state: open, color: green}
  red ball: {kind: movable, on: coffee table, color: red}
  blue ball: {kind: movable, in: box, color: blue}
  milk: {kind: movable, in: fridge, color: grey, aliases: [milk carton]}
agent: {direction: east}
task: {object: milk, support: coffee table, room: living room}
