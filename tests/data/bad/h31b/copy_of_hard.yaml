# accept: 7x7  rooms: living room, kitchen
# hard.yaml: the paper's hard scene (its Figure 6): the kitchen door is locked, its key
# lies in the living room, and the apple is in the closed fridge.
name: hard
description: Two rooms joined by a locked door; the key is on the floor, the apple in the fridge.
map: |
  #######
  #@.K#F#
  #...#.#
  #...#.#
  #...L.#
  #.T.#.#
  #######
rooms:
  living room: [1, 1]
  kitchen: [5, 1]
objects:
  K: {name: key, kind: key, color: yellow}
  L: {name: door, kind: door, state: locked, color: yellow}
  F: {name: fridge, kind: container, state: closed, color: blue}
  T: {name: table, kind: support, color: purple}
  apple: {kind: movable, in: fridge, color: red}
agent: {direction: random}
task: {object: apple, support: table, room: living room}
