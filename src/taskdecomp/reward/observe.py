"""Observations of the sub-task automaton: the index of the current sub-task, and where its
target is.

Holds:
    ObserveSubtask -- the add-on wrapper giving the index (for policies without memory).
    ObserveTarget -- the add-on wrapper giving the current target's place relative to the
        agent, as a point-goal agent's compass (ours).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from minigrid.core.constants import DIR_TO_VEC

from taskdecomp.reward.navigation import target_cell
from taskdecomp.reward.wrapper import core_of
from taskdecomp.scene.geometry import as_cell

__all__ = ["ObserveSubtask", "ObserveTarget"]


class _Observed(gym.Wrapper):
    """The observation gains one entry, ``key`` in ``space``, whose value ``value()`` reads
    from the reward core after every reset and step; reward and dynamics are untouched."""

    key: str

    def __init__(self, env: gym.Env, space: spaces.Space) -> None:
        super().__init__(env)
        self.core = core_of(env)
        self.observation_space = spaces.Dict(
            {**env.observation_space.spaces, self.key: space}  # type: ignore[attr-defined]
        )

    def value(self) -> Any:
        raise NotImplementedError

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        return {**obs, self.key: self.value()}, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return {**obs, self.key: self.value()}, reward, terminated, truncated, info


class ObserveSubtask(_Observed):
    """The observation gains ``subtask``: the current sub-task's index (0-based, n' once all
    are done), a Discrete(n' + 1) space; reward and dynamics are untouched."""

    key = "subtask"

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env, spaces.Discrete(len(core_of(env).subtasks) + 1))

    def value(self) -> int:
        return self.core.done


class ObserveTarget(_Observed):
    """The observation gains ``target``: three numbers in [-1, 1], the current sub-task's
    target (:func:`~taskdecomp.reward.navigation.target_cell`) ahead of the agent and to its
    right, each over the grid's larger side, and 1 when there is a target (0, with zero
    offsets, for a drop, an object in hand, or once all sub-tasks are done). The agent's
    view is 7x7 cells; this tells it where to go beyond it, as a point-goal compass does.
    Reward and dynamics are untouched."""

    key = "target"

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env, spaces.Box(-1.0, 1.0, (3,), np.float32))

    def value(self) -> np.ndarray:
        return self.target()

    def target(self) -> np.ndarray:
        core = self.core
        env = core.scene_env
        if core.done >= len(core.subtasks):
            return np.zeros(3, np.float32)
        cell = target_cell(env, core.subtasks[core.done])
        if cell is None:
            return np.zeros(3, np.float32)
        x, y = as_cell(env.agent_pos)
        dx, dy = cell[0] - x, cell[1] - y
        fx, fy = (int(v) for v in DIR_TO_VEC[env.agent_dir])
        size = max(env.width, env.height)
        # MiniGrid's right vector is (-fy, fx)
        ahead, right = dx * fx + dy * fy, -dx * fy + dy * fx
        return np.array([ahead / size, right / size, 1.0], np.float32)
