"""Start states along the plan (ours): a reverse curriculum over the sub-tasks.

Holds:
    PlanStarts -- the add-on wrapper: some episodes start with the first sub-tasks done.

The runs that fail on a long house end their episodes with most sub-tasks done: what is
hard to learn is the end of the chain, which an episode from the scene's start reaches
rarely. Starting some episodes part-way along the plan shows the learner the end of the
chain as often as its beginning (as learning from a demonstration's later states does).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from taskdecomp.abstraction.realize import drop_cell
from taskdecomp.reward.navigation import target_cell
from taskdecomp.reward.rules import ACTION_OF_VERB
from taskdecomp.reward.wrapper import core_of
from taskdecomp.simulator.navigation import path_to_face

__all__ = ["PlanStarts"]


class PlanStarts(gym.Wrapper):
    """With probability ``fraction`` an episode starts with its first k sub-tasks done, k
    drawn uniformly from 1 to n' - 1: after the reset, a scripted agent carries them out in
    order (the shortest walk to face each target, with doors and things as they are, then
    its manipulation; a drop where it leaves the room connected), each action stepped
    through the whole reward stack, so the sub-task counter and the potentials follow, and
    none shown to the learner; then the episode's clock starts (MiniGrid's step count is
    set to 0). ``info['plan_start']`` is k, 0 for an episode from the scene's start: the
    training log counts only those, so success and frames to solve mean what they mean
    without the add-on. The scripted steps are not frames: the learner takes no action in
    them. The draws use a generator of their own, seeded by the first reset's seed."""

    def __init__(self, env: gym.Env, fraction: float) -> None:
        super().__init__(env)
        self.core = core_of(env)
        self.fraction = fraction
        self.rng: np.random.Generator | None = None
        self.start = 0

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        if seed is not None or self.rng is None:
            self.rng = np.random.default_rng([seed or 0, 0x57A2])
        self.start = 0
        n = len(self.core.subtasks)
        if n > 1 and self.rng.random() < self.fraction:
            obs, info = self._advance(obs, info, int(self.rng.integers(1, n)))
        return obs, {**info, "plan_start": self.start}

    def _advance(self, obs, info, k: int):
        """Carry out the first ``k`` sub-tasks; stop early where the script cannot go on."""
        env = self.core.scene_env
        for sub in self.core.subtasks[:k]:
            done = self.core.done
            cell = drop_cell(env) if sub.verb == "drop" else target_cell(env, sub)
            path = path_to_face(env, cell) if cell is not None else None
            if path is None:
                break
            for action in [*path, ACTION_OF_VERB[sub.verb]]:
                obs, _, terminated, truncated, info = self.env.step(action)
                if terminated or truncated:  # not reached by a plan's prefix; started afresh
                    obs, info = self.env.reset()
                    self.start = 0
                    return obs, info
            if self.core.done != done + 1:
                break
            self.start = self.core.done
        env.step_count = 0
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return obs, reward, terminated, truncated, {**info, "plan_start": self.start}
