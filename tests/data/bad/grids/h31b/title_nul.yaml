title: "my\0grid"
scenes: [medium]
