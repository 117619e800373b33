"""Gymnasium ids of taskdecomp, registered on ``import taskdecomp``.

Holds:
    register_envs -- ``taskdecomp/<Scene>-v0`` (the bare scene env) and
        ``taskdecomp/<Scene>-<Reward>-v0`` (with the sub-task reward) for each bundled scene;
        ``taskdecomp/Scene-v0`` and ``taskdecomp/SceneReward-v0`` take ``scene=PATH``.
    env_id, reward_env_id -- the id of a bundled scene (and reward).

This module names entry points as strings, so registering imports neither MiniGrid's env
classes nor TextWorld.
"""

from __future__ import annotations

from taskdecomp.reward_names import REWARDS
from taskdecomp.scene.loader import bundled_scenes

__all__ = ["env_id", "register_envs", "reward_env_id"]

SCENE_ENTRY_POINT = "taskdecomp.simulator.env:SceneEnv"
REWARD_ENTRY_POINT = "taskdecomp.reward.registration:make_reward_env"


def env_id(scene_name: str) -> str:
    """``"medium"`` -> ``"taskdecomp/Medium-v0"``."""
    return f"taskdecomp/{scene_name.title().replace(' ', '')}-v0"


def reward_env_id(scene_name: str, reward: str) -> str:
    """``("medium", "dense")`` -> ``"taskdecomp/Medium-Dense-v0"``."""
    return f"taskdecomp/{scene_name.title().replace(' ', '')}-{reward.title()}-v0"


def _register(id: str, entry_point: str, **kwargs) -> None:
    import gymnasium as gym  # here, not above: ``import taskdecomp`` need not load Gymnasium

    if id not in gym.registry:
        gym.register(id=id, entry_point=entry_point, kwargs=kwargs)


def register_envs() -> None:
    """Register every id; calling it again changes nothing."""
    for name in bundled_scenes():
        _register(env_id(name), SCENE_ENTRY_POINT, scene=name)
        for reward in REWARDS:
            _register(reward_env_id(name, reward), REWARD_ENTRY_POINT, scene=name, reward=reward)
    _register("taskdecomp/Scene-v0", SCENE_ENTRY_POINT)
    _register("taskdecomp/SceneReward-v0", REWARD_ENTRY_POINT)
