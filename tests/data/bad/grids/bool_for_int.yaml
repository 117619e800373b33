scenes: [medium]
settings: {procs: true}
