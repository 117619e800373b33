"""A training env's state as plain data: how its episode began and the actions since.

Holds:
    EpisodeRecord -- the outermost wrapper of a training env: at each reset it notes the
        reset's seed and options and the states of the random generators of the stack
        under it (before the reset draws from them); at each step, the action.
    records_of -- every env's record, from a vector env in this process or in rollout
        workers.
    replayed -- envs made anew (by their thunks) and brought to the records' states, with
        their last observations.
    ReplayError -- a record that does not bring a new env where the old one was.

Why: an episode of an env is a function of the env's settings (the run's config), the
states of its random generators at the episode's reset and the actions since; every layer
starts afresh at a reset (an add-on with state across episodes keeps it in a
``np.random.Generator``, as Gymnasium's envs do, or gets a record of its own here). So a
checkpoint keeps these, JSON, and no object: the stack is built again from the config,
whatever its classes and attributes are called now, and replays at most one episode per
env. The generators are matched by their place in the stack, not by name.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import gymnasium as gym
import numpy as np

from taskdecomp.errors import TaskdecompError

__all__ = ["EpisodeRecord", "ReplayError", "records_of", "replayed"]


class ReplayError(TaskdecompError):
    """A record that does not bring a new env where the old one was."""


def _generators(env: gym.Env) -> Iterator[np.random.Generator]:
    """The random generators held by the layers of ``env``'s stack, outermost first (each
    layer's in the order it made them), each once."""
    seen: set[int] = set()
    layer: Any = env
    while True:
        for value in vars(layer).values():
            if isinstance(value, np.random.Generator) and id(value) not in seen:
                seen.add(id(value))
                yield value
        if not isinstance(layer, gym.Wrapper):
            return
        layer = layer.env


class EpisodeRecord(gym.Wrapper):
    """Notes how the current episode began (the reset's seed and options, the generators'
    states before it) and the actions taken since: :meth:`record`."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        self._record: dict = {"seed": None, "options": None, "generators": [], "actions": []}

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self._record = {
            "seed": seed,
            "options": options,
            "generators": [g.bit_generator.state for g in _generators(self.env)],
            "actions": [],
        }
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        self._record["actions"].append(int(action))
        return self.env.step(action)

    def record(self) -> dict:
        """The record, JSON-able: seed, options, generators (states), actions."""
        return {**self._record, "actions": list(self._record["actions"])}


def records_of(vec_env) -> list[dict]:
    """Every env's record (its EpisodeRecord's), in env order."""
    return vec_env.env_method("record")


def replayed(
    thunks: list[Callable[[], gym.Env]], records: list[dict]
) -> list[tuple[EpisodeRecord, dict]]:
    """(env, its last observation) per thunk: the env wrapped in an EpisodeRecord, reset
    and stepped as its record says."""
    if len(thunks) != len(records):
        raise ReplayError(f"the checkpoint holds {len(records)} envs, the run makes {len(thunks)}")
    envs = []
    for index, (thunk, record) in enumerate(zip(thunks, records, strict=True)):
        env = EpisodeRecord(thunk())
        if record["seed"] is None:
            env.reset(seed=0)  # makes the generators the record's states go into
            mine = list(_generators(env.env))
            if len(mine) != len(record["generators"]):
                raise ReplayError(
                    f"env {index}: the checkpoint holds {len(record['generators'])} random "
                    f"generators, the env now has {len(mine)}"
                )
            for generator, state in zip(mine, record["generators"], strict=True):
                if generator.bit_generator.state["bit_generator"] != state["bit_generator"]:
                    raise ReplayError(f"env {index}: a random generator of another kind")
                generator.bit_generator.state = state
        obs, _ = env.reset(seed=record["seed"], options=record["options"])
        for step, action in enumerate(record["actions"]):
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                raise ReplayError(f"env {index}: its episode ended at replayed step {step + 1}")
        envs.append((env, obs))
    return envs
