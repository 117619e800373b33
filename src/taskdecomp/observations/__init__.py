"""Observations a policy reads beside the image: the sub-task, its target, its kind, the
way there."""
