scenes: [attic]
