# expect: a map needs at least 3 rows
map: |
  ##
  ##
rooms: {}
