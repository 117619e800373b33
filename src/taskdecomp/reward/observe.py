"""The sub-task observation: the index of the current sub-task, for policies without memory.

Holds:
    ObserveSubtask -- the add-on wrapper over a SubTaskReward.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
from gymnasium import spaces

from taskdecomp.reward.wrapper import core_of

__all__ = ["ObserveSubtask"]


class ObserveSubtask(gym.Wrapper):
    """The observation gains ``subtask``: the current sub-task's index (0-based, n' once all
    are done), a Discrete(n' + 1) space; reward and dynamics are untouched."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        self.core = core_of(env)
        self.observation_space = spaces.Dict(
            {
                **env.observation_space.spaces,  # type: ignore[attr-defined]  # a Dict
                "subtask": spaces.Discrete(len(self.core.subtasks) + 1),
            }
        )

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        return {**obs, "subtask": self.core.done}, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return {**obs, "subtask": self.core.done}, reward, terminated, truncated, info
