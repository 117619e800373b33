"""The policies the executor drives, and the one place a run folder's policy is loaded.

Holds:
    Policy -- what the loop needs of a policy: ``reset(env, episode)`` before a run's first
        step (``episode`` True) and at each new sub-task or plan (False), ``act(obs, env)``
        the action for the observation.
    TrainedPolicy -- a run's model (model.zip), greedy, its memory kept across the sub-tasks
        and the re-plans of one run.
    OraclePolicy -- the simulator's shortest moves to the current sub-task's target, then
        its manipulation (``--policy oracle``): the loop's upper bound, which knows the grid.
    RandomPolicy -- uniform actions from a seed: the lower bound.
    load_policy -- the policy of a run folder, checked against the env it will act in.
"""

from __future__ import annotations

import random
from pathlib import Path
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from taskdecomp.abstraction.realize import drop_cell
from taskdecomp.errors import TaskdecompError
from taskdecomp.reward.navigation import target_cell
from taskdecomp.reward.rules import ACTION_OF_VERB
from taskdecomp.reward.wrapper import core_of
from taskdecomp.scene.geometry import as_cell
from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.simulator.navigation import path_to_face

__all__ = ["OraclePolicy", "Policy", "RandomPolicy", "TrainedPolicy", "load_policy"]


class Policy(Protocol):
    """A policy the executor can drive (:func:`taskdecomp.executor.loop.execute`)."""

    def reset(self, env: gym.Env, episode: bool) -> None:
        """A run starts (``episode``), or a new sub-task or a new plan is due (not)."""

    def act(self, obs: dict, env: gym.Env) -> int:
        """The action for ``obs``, the observation of the env's wrapper stack (``env`` for a
        policy that reads the simulator)."""
        ...


class TrainedPolicy:
    """A trained model's greedy action (SB3's ``predict``), its recurrent state cleared when a
    run starts and carried across its sub-tasks and re-plans (as in training, where one
    episode's memory spans its sub-tasks). A policy told the sub-task's index sees at most
    the last index it was trained on (a longer plan's later sub-tasks read as its last)."""

    def __init__(self, model: Any) -> None:
        self.model = model
        self.state: Any = None
        self.first = True
        space = model.observation_space
        subtask = space.spaces.get("subtask") if hasattr(space, "spaces") else None
        self.index_limit = int(subtask.n) - 1 if subtask is not None else None

    def reset(self, env: gym.Env, episode: bool) -> None:
        if episode:
            self.state, self.first = None, True

    def act(self, obs: dict, env: gym.Env) -> int:
        if self.index_limit is not None and "subtask" in obs:
            obs = {**obs, "subtask": min(int(obs["subtask"]), self.index_limit)}
        start = np.array([self.first], dtype=bool)
        action, self.state = self.model.predict(obs, state=self.state, episode_start=start,
                                                deterministic=True)  # fmt: skip
        self.first = False
        return int(action)


def _final_room(env: SceneEnv) -> str | None:
    spec = env.task_spec
    if spec is None:
        return env.task.room
    return spec.reach[-1].room if spec.reach else None


def _piece(env: SceneEnv, cell) -> frozenset:
    """Every cell of the piece of furniture ``cell`` is a cell of, else the cell alone."""
    for holder in env.scene.holders:
        if cell in holder.covers:
            return frozenset(holder.covers)
    return frozenset({cell})


def _first(path) -> int:
    return int(path[0]) if path else int(HomeActions.left)


class OraclePolicy:
    """Faces the current sub-task's target by the fewest moves over the grid as it is now
    (:func:`taskdecomp.simulator.navigation.path_to_face`) and does its manipulation; drops
    on the nearest cell that keeps the room connected; once all are done, walks into the
    goal's room. Turns left where it finds no way (a door the plan does not open closed
    behind its back): the loop's budget then calls for a re-plan."""

    def reset(self, env: gym.Env, episode: bool) -> None:
        """Nothing to remember: every action is read from the simulator's state."""

    def act(self, obs: dict, env: gym.Env) -> int:
        core = core_of(env)
        scene_env = core.scene_env
        front = as_cell(scene_env.front_pos)
        if core.done >= len(core.subtasks):
            room = _final_room(scene_env)
            cells = scene_env.scene.room(room).cells if room else frozenset()
            return _first(path_to_face(scene_env, cells, into=True) if cells else None)
        sub = core.subtasks[core.done]
        if sub.verb == "drop":
            cell = drop_cell(scene_env) if scene_env.scene.zone_of(scene_env.agent_pos) else None
            if cell is None:
                return int(HomeActions.forward)
            if front == cell:
                return int(HomeActions.drop)
            return _first(path_to_face(scene_env, cell))
        target = target_cell(scene_env, sub)
        if target is None:
            return int(HomeActions.left)
        piece = _piece(scene_env, target)
        if front in piece:
            return int(ACTION_OF_VERB[sub.verb])
        return _first(path_to_face(scene_env, piece))


class RandomPolicy:
    """Each action drawn uniformly by ``random.Random(seed)``, the draws going on across
    the sub-tasks of a run and starting again with each run."""

    def __init__(self, seed: int = 0) -> None:
        self.seed = seed
        self.rng = random.Random(seed)

    def reset(self, env: gym.Env, episode: bool) -> None:
        if episode:
            self.rng = random.Random(self.seed)

    def act(self, obs: dict, env: gym.Env) -> int:
        return self.rng.randrange(len(HomeActions))


def load_policy(run_dir: str | Path, env: gym.Env) -> Policy:
    """The policy of the run folder ``run_dir`` (its model.zip), to act in ``env`` (the
    run's wrapper stack, :func:`taskdecomp.executor.api.run_env`).

    The one place the executor loads a trained policy: a run of another kind (one trained
    on many commands) is loaded here.

    Raises:
        TaskdecompError: no model.zip, or the model observes other entries than ``env``
            gives (the run was trained with other observation add-ons).
    """
    from taskdecomp.train.trainer import load_model

    run_dir = Path(run_dir)
    if not (run_dir / "model.zip").is_file():
        raise TaskdecompError(f"{run_dir}: no model.zip; give the folder of a finished run "
                              "(`taskdecomp train` prints it) or --policy oracle")  # fmt: skip
    model = load_model(run_dir)[1]
    wants = set(getattr(model.observation_space, "spaces", {}))
    gives = set(env.observation_space.spaces)  # type: ignore[attr-defined]
    if wants != gives:
        raise TaskdecompError(
            f"{run_dir}/model.zip observes {sorted(wants)}, the run's env gives "
            f"{sorted(gives)}; train the run again with this version"
        )
    return TrainedPolicy(model)
