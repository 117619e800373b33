# expect: objects.F.aliases: aliases must be a list of names of letters, digits and spaces
map: |
  #####
  #@.F#
  #.A.#
  #####
rooms: {kitchen: [1, 1]}
objects:
  F: {name: fridge, kind: container, aliases: refrigerator}
  A: {name: apple, kind: movable}
