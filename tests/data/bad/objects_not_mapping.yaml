# expect: must be a mapping of name: value
map: |
  ####
  #@.#
  ####
rooms: {hall: [1, 1]}
objects: [1, 2]
