"""The idle penalty (ours): a step that changes nothing costs a set amount.

Holds:
    IdlePenalty -- the add-on wrapper over a SubTaskReward.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from taskdecomp.reward.wrapper import RewardError, core_of
from taskdecomp.simulator.env import MANIPULATION, HomeActions

__all__ = ["IdlePenalty"]


class IdlePenalty(gym.Wrapper):
    """Subtracts ``penalty`` for an idle step and adds ``idle`` to ``info``.

    A step is idle when it changes nothing: a forward into a wall, a closed door or an
    object, or a manipulation that had no effect (the shield blocked or undid it, or there
    was nothing to act on). The environment is deterministic, so dropping an idle step from
    an episode reaches the same states a step sooner, which every reward here pays at least
    as well (the time factor only shrinks, the potentials telescope): no optimal policy takes
    an idle step, and the penalty leaves the optimal policies as they were while it makes the
    loops a greedy policy can fall into cost something. A turn is never idle.
    """

    def __init__(self, env: gym.Env, penalty: float) -> None:
        super().__init__(env)
        if not penalty > 0.0:
            raise RewardError(f"idle_penalty must be more than 0 to apply, got {penalty}")
        self.scene_env = core_of(env).scene_env
        self.penalty = float(penalty)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        return obs, {**info, "idle": False}

    def step(self, action):
        env = self.scene_env
        action = int(action)
        if action in MANIPULATION:
            key = env.front_key()
            obs, reward, terminated, truncated, info = self.env.step(action)
            idle = key == env.front_key()
        else:
            x, y = env.agent_pos
            obs, reward, terminated, truncated, info = self.env.step(action)
            idle = action == HomeActions.forward and env.agent_pos[0] == x and env.agent_pos[1] == y
        if idle:
            reward = float(reward) - self.penalty
        return obs, reward, terminated, truncated, {**info, "idle": idle}
