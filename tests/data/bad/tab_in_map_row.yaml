# expect: a tab has no entry under objects
map: "#####\n#@\t.#\n#...#\n#####\n"
rooms: {hall: [1, 1]}
objects: {}
