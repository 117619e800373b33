"""Reward envs from a scene and a task, with the sub-tasks planned once and cached on disk.

Holds:
    make_reward_env -- a SceneEnv wrapped in SubTaskReward and the add-ons asked for, from a
        scene name, path or Scene.

The ids ``taskdecomp/<Scene>-<Reward>-v0`` (see :mod:`taskdecomp.registry`) call
``make_reward_env``; Gymnasium records their keyword arguments, add-ons included, in the
env's spec.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym

from taskdecomp.ltl import TaskSpec, resolve_task
from taskdecomp.planner.cache import cached_subtasks
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.addons import apply_addons, split_addons
from taskdecomp.reward.wrapper import SubTaskReward
from taskdecomp.scene import Scene, load_scene
from taskdecomp.scene.structure import require_structure
from taskdecomp.task import Task

__all__ = ["make_reward_env"]


def make_reward_env(
    scene: Scene | str | Path = "medium",
    reward: str = "dense",
    task: Task | str | None = None,
    subtasks: tuple[SubTask, ...] | None = None,
    shield: bool | None = None,
    gamma: float = 0.99,
    plan_seed: int = 1,
    planner: str = "optimal",
    spec: TaskSpec | str | None = None,
    **kwargs: Any,
) -> gym.Env:
    """A scene env with the sub-task reward for ``task`` (a Task, a command in words, or the
    scene's default), or for a task with time ``spec`` (an LTLf formula); the sub-tasks
    are planned unless given, by the optimal planner
    (``planner='q-learning'``: Table A1's Q-learning, seed ``plan_seed``).

    Keywords named by a reward add-on (:data:`~taskdecomp.reward.addons.ADDONS`:
    ``navigation``, ``idle_penalty``, ``observe_subtask``) turn it on; the rest go to the
    scene env (``max_steps``, ``render_mode``).

    Example:
        >>> env = make_reward_env("medium", reward="dense", navigation=True)
        >>> [s.text for s in env.get_wrapper_attr("subtasks")]
        ['open door', 'open fridge', 'take apple from fridge', 'put apple on table']
    """
    from taskdecomp.simulator.env import SceneEnv

    addons, env_kwargs = split_addons(kwargs)
    scene = scene if isinstance(scene, Scene) else load_scene(scene)
    task, spec = resolve_task(scene, task, spec)
    require_structure(scene)
    if subtasks is None:
        subtasks = cached_subtasks(scene, (task,), seed=plan_seed, planner=planner, spec=spec)
    env = SceneEnv(scene=scene, task=task, spec=spec, **env_kwargs)
    return apply_addons(SubTaskReward(env, subtasks, reward, shield, gamma), addons)
