scenes: [medium]
settings: {task: put the aple on the table}
