# expect: objects.apple.aliases: alias 'kitchen' is already used by rooms.kitchen
map: |
  #####
  #@.F#
  #...#
  #####
rooms: {kitchen: [1, 1]}
objects:
  F: {name: fridge, kind: container}
  apple: {kind: movable, in: fridge, aliases: [Kitchen]}
