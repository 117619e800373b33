# expect: a tab is not a map character
map: "#####\n#@\t.#\n#...#\n#####\n"
rooms: {hall: [1, 1]}
objects: {}
