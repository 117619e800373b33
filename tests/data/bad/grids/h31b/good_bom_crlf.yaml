scenes: [easy]
rewards: [dense]
