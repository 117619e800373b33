title: ""
scenes: [medium]
