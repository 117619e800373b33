"""The reward's error, apart from the wrappers so that the add-ons' registry (read by every
command's flags) imports no simulator."""

from __future__ import annotations

from taskdecomp.errors import TaskdecompError

__all__ = ["RewardError"]


class RewardError(TaskdecompError):
    """A reward wrapper asked for something it cannot do."""
