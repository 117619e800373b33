# expect: not valid YAML
# medium.yaml: the paper's running example (its Figures 2 and 4)
name: medium
description: Two rooms joined by a door; the apple is in the closed fridge.
map: |
  ######
  #@.#F#
  #..#.#
  #..D.#
  #.T#.#
  ######
rooms:                      # a name for each room, by any one of its cells [x, y]
  living room: [1, 1]
  kitchen: [4, 1]
objects:                    # a map letter, or a name for what is not on the map
  D: {name: door, kind: door, state: closed, color: yellow}
  F: {name: fridge, kind: container, state: closed, color: blue}
  T: {name: table, kind: support, color: purple}
  apple: {kind: movable, in: fridge, color: red}
agent: {direction: random}  # '@' marks the start cell; or east/south/west/north
task: {object: apple, support: table, room: living room}   # the menu's default
---
name: other
