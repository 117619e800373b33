scenes: [""]
