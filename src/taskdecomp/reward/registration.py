"""Reward envs from a scene and a task, with the sub-tasks planned once and cached on disk.

Holds:
    cached_subtasks -- the planner's sub-tasks for a scene and tasks, from the disk cache or
        planned now (Q-learning seed 1) and cached by the scene's and tasks' content.
    make_reward_env -- a SceneEnv wrapped in SubTaskReward, from a scene name, path or Scene.

The ids ``taskdecomp/<Scene>-<Reward>-v0`` (see :mod:`taskdecomp.registry`) call
``make_reward_env``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.wrapper import SubTaskReward
from taskdecomp.scene import Scene, load_scene
from taskdecomp.task import Task, default_task

__all__ = ["cached_subtasks", "make_reward_env"]


def cached_subtasks(scene: Scene, tasks: tuple[Task, ...], seed: int = 1) -> tuple[SubTask, ...]:
    """The sub-tasks of the plan, planned once per scene content, tasks and seed."""
    from taskdecomp.abstraction.game import cache_dir, content_key
    from taskdecomp.files import write_json
    from taskdecomp.planner.plan import load_plan, make_plan

    path = (
        cache_dir()
        / "plans"
        / f"{scene.name.replace(' ', '_')}-{content_key(scene, tasks)}-seed{seed}.json"
    )
    if path.is_file():
        return load_plan(path, scene)
    plan = make_plan(scene, tasks, seed=seed)
    write_json(path, plan.to_dict(), indent=1)
    return plan.subtasks


def make_reward_env(
    scene: Scene | str | Path = "medium",
    reward: str = "dense",
    task: Task | None = None,
    subtasks: tuple[SubTask, ...] | None = None,
    shield: bool | None = None,
    gamma: float = 0.99,
    observe_subtask: bool = False,
    navigation: bool = False,
    idle_penalty: float = 0.0,
    plan_seed: int = 1,
    **env_kwargs: Any,
) -> SubTaskReward:
    """A scene env with the sub-task reward; the sub-tasks are planned unless given.

    Example:
        >>> env = make_reward_env("medium", reward="dense")
        >>> [s.text for s in env.subtasks]
        ['open door', 'open fridge', 'take apple from fridge', 'put apple on table']
    """
    from taskdecomp.simulator.env import SceneEnv

    scene = scene if isinstance(scene, Scene) else load_scene(scene)
    task = task if task is not None else default_task(scene)
    if subtasks is None:
        subtasks = cached_subtasks(scene, (task,), seed=plan_seed)
    env = SceneEnv(scene=scene, task=task, **env_kwargs)
    return SubTaskReward(
        env, subtasks, reward, shield, gamma, observe_subtask, navigation, idle_penalty
    )
