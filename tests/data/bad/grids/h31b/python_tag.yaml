scenes: !!python/object:os.system [medium]
