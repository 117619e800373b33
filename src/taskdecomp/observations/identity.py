"""The identity of the current sub-task's things: what the policy is told in place of the
way to the target when it must find the target itself.

Holds:
    ObserveIdentity -- the add-on wrapper giving the kind and colour of the current
        sub-task's object and of its target, as the agent's view encodes them (ours).
    IDENTITY_TYPES -- the MiniGrid object types of that code, in order.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from minigrid.core.constants import COLOR_TO_IDX, OBJECT_TO_IDX

from taskdecomp.observations.plan import _Observed
from taskdecomp.simulator.objects import CONTAINER_TYPE, SUPPORT_TYPE

__all__ = ["IDENTITY_SIZE", "IDENTITY_TYPES", "ObserveIdentity"]

#: the view's object types a sub-task names: door, key, movable (MiniGrid's ball), container,
#: support
IDENTITY_TYPES = (
    OBJECT_TO_IDX["door"],
    OBJECT_TO_IDX["key"],
    OBJECT_TO_IDX["ball"],
    CONTAINER_TYPE,
    SUPPORT_TYPE,
)
_PART = len(IDENTITY_TYPES) + len(COLOR_TO_IDX)
#: two parts: the sub-task's object, then its target (the holder taken from, put on or into)
IDENTITY_SIZE = 2 * _PART


class ObserveIdentity(_Observed):
    """The observation gains ``identity``: 22 numbers in {0, 1}, the current sub-task's
    object's type (door, key, movable, container, support) and colour (MiniGrid's six)
    one-hot, then the same of its target (all 0 for a sub-task without one), all 0 once
    every sub-task is done. The same codes the 7x7 view shows a thing by, so a policy can
    match what it is told to what it sees; the same size in every home (a home's names
    are not in it). Reward and dynamics are untouched."""

    key = "identity"

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env, spaces.Box(0.0, 1.0, (IDENTITY_SIZE,), np.float32))

    def value(self) -> np.ndarray:
        code = np.zeros(IDENTITY_SIZE, np.float32)
        core = self.core
        if core.done >= len(core.subtasks):
            return code
        sub = core.subtasks[core.done]
        objects = core.scene_env.objects
        for part, name in enumerate((sub.object, sub.target)):
            if name is None:
                continue
            world = objects[name]
            base = part * _PART
            kind = OBJECT_TO_IDX[world.type]
            if kind in IDENTITY_TYPES:
                code[base + IDENTITY_TYPES.index(kind)] = 1.0
            code[base + len(IDENTITY_TYPES) + COLOR_TO_IDX[world.color]] = 1.0
        return code
