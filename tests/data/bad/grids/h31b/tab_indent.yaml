scenes: [medium]
settings:
	frames: 2048
