scenes: &s [medium]
rewards: *s
