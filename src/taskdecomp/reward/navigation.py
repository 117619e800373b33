"""The navigation potential (ours): potential-based shaping toward the current sub-task's
target.

Holds:
    NavigationShaping -- the add-on wrapper over a SubTaskReward.
    NAVIGATION_WEIGHT -- the largest value of the potential.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.wrapper import core_of
from taskdecomp.scene.geometry import as_cell
from taskdecomp.simulator.navigation import distances_to_face

__all__ = ["NAVIGATION_WEIGHT", "NavigationShaping", "target_cell"]

#: Phi_nav spans [-NAVIGATION_WEIGHT, 0]. Chosen on medium (seeds 1, 2) from 0.4 and 4: with
#: the paper's dense reward 0.4 solved in 34.8k frames, 4 in 18.4k; hard is the check left out
NAVIGATION_WEIGHT = 4.0


def target_cell(env, sub: SubTask):
    """Where the agent must go for ``sub`` in the scene env ``env`` now: the door or
    container to open, the holder or cell of the object to take, the support or container
    to put on or into; None for a drop (anywhere) or an object already in hand."""
    if sub.verb in ("open", "close"):
        return as_cell(env.objects[sub.object].cur_pos)
    if sub.verb in ("put", "insert") and sub.target is not None:
        return as_cell(env.objects[sub.target].cur_pos)
    if sub.verb == "take":
        view = env.object_view(sub.object)
        if view.carried:
            return None
        world = env.objects[view.holder] if view.holder else env.objects[sub.object]
        return as_cell(world.cur_pos)
    return None


class NavigationShaping(gym.Wrapper):
    """Adds ``gamma * Phi_nav(s') - Phi_nav(s)`` to any sub-task reward.

    ``Phi_nav = -NAVIGATION_WEIGHT * d / d_max``: d the fewest moves from the agent's cell to
    one next to the current sub-task's target (the door or container to open, the holder or
    cell of the object to take, the support or container to put on or into;
    :func:`~taskdecomp.simulator.navigation.distances_to_face`), d_max the largest such
    distance in the scene, 0 for a drop, once all are done and at a terminal state. Being
    potential-based shaping over (state, sub-task), it leaves the optimal policy of the
    reward under it unchanged and tells the policy which way to walk. ``info['shaping']``
    gains the term (added to the potential reward's own, if any).
    """

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        self.core = core_of(env)
        self._fields: dict = {}  # target cell -> (distance field, its largest distance)
        self._phi = 0.0

    def potential(self) -> float:
        """Phi_nav of the current state."""
        core = self.core
        if core.done >= len(core.subtasks):
            return 0.0
        target = target_cell(core.scene_env, core.subtasks[core.done])
        if target is None:
            return 0.0
        if target not in self._fields:
            field = distances_to_face(core.scene_env.scene, target)
            self._fields[target] = (field, max(field.values(), default=0) or 1)
        field, largest = self._fields[target]
        distance = field.get(as_cell(core.scene_env.agent_pos), largest)
        return -NAVIGATION_WEIGHT * distance / largest

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        self._phi = self.potential()
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        before, self._phi = self._phi, self.potential()
        shaping = (0.0 if terminated else self.core.gamma * self._phi) - before
        info = {**info, "shaping": info.get("shaping", 0.0) + shaping}
        return obs, float(reward) + shaping, terminated, truncated, info
