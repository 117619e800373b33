"""Making the env of any scene file.

Holds:
    make_env -- a SceneEnv from a bundled name, a path or a Scene.
    env_id -- the Gymnasium id of a bundled scene (see :mod:`taskdecomp.registry`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from taskdecomp.registry import env_id
from taskdecomp.scene import Scene
from taskdecomp.simulator.env import SceneEnv
from taskdecomp.task import Task

__all__ = ["env_id", "make_env"]


def make_env(scene: Scene | str | Path, task: Task | None = None, **kwargs: Any) -> SceneEnv:
    """The MiniGrid env of a scene: a bundled name ("medium"), a YAML path, or a Scene.

    Example:
        >>> env = make_env("medium")
        >>> obs, info = env.reset(seed=1)
        >>> obs["image"].shape, obs["mission"]
        ((7, 7, 3), 'put the apple on the table in the living room')
    """
    return SceneEnv(scene=scene, task=task, **kwargs)
