"""Gymnasium ids for the bundled scenes, and making an env from any scene file.

Holds:
    register_envs -- registers ``taskdecomp/<Scene>-v0`` for each bundled scene and
        ``taskdecomp/Scene-v0`` (pass ``scene=PATH``); run on ``import taskdecomp``.
    make_env -- a SceneEnv from a bundled name, a path or a Scene.
    env_id -- the id of a bundled scene.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym

from taskdecomp.scene import Scene, bundled_scenes
from taskdecomp.simulator.env import SceneEnv
from taskdecomp.task import Task

__all__ = ["ENTRY_POINT", "env_id", "make_env", "register_envs"]

ENTRY_POINT = "taskdecomp.simulator.env:SceneEnv"


def env_id(scene_name: str) -> str:
    """``"medium"`` -> ``"taskdecomp/Medium-v0"``."""
    return f"taskdecomp/{scene_name.title().replace(' ', '')}-v0"


def register_envs() -> None:
    """Register the ids; calling it again changes nothing."""
    for name in bundled_scenes():
        if env_id(name) not in gym.registry:
            gym.register(id=env_id(name), entry_point=ENTRY_POINT, kwargs={"scene": name})
    if "taskdecomp/Scene-v0" not in gym.registry:
        gym.register(id="taskdecomp/Scene-v0", entry_point=ENTRY_POINT)


def make_env(scene: Scene | str | Path, task: Task | None = None, **kwargs: Any) -> SceneEnv:
    """The MiniGrid env of a scene: a bundled name ("medium"), a YAML path, or a Scene.

    Example:
        >>> env = make_env("medium")
        >>> obs, info = env.reset(seed=1)
        >>> obs["image"].shape, obs["mission"]
        ((7, 7, 3), 'put the apple on the table in the living room')
    """
    return SceneEnv(scene=scene, task=task, **kwargs)
