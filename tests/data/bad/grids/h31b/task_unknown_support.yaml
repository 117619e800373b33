scenes: [medium]
settings: {task: put the apple on the sofa}
