scenes: [medium]
shields: ["yes"]
