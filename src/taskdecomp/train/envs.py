"""The training envs: the reward env of a config, with the wrapper stack written out.

Holds:
    PolicyObservation -- keeps the image (and the sub-task index) of the observation; SB3
        takes no text space, and rl-starter-files' network reads the image alone.
    make_env -- a thunk for a vector env: reward env -> PolicyObservation -> Monitor.
    make_vec_env -- ``procs`` envs in one process (two cores gain nothing from subprocesses
        for an env this cheap), seeded ``seed, seed + 1, ...``.
"""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym
from gymnasium import spaces
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

from taskdecomp.reward import make_reward_env
from taskdecomp.train.config import TrainConfig

__all__ = ["PolicyObservation", "make_env", "make_vec_env"]

MONITOR_KEYS = ("success", "subtasks_done")


class PolicyObservation(gym.ObservationWrapper):
    """{image, direction, mission[, subtask]} -> {image[, subtask]}."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        keys = [k for k in ("image", "subtask") if k in env.observation_space.spaces]
        self.keys = keys
        self.observation_space = spaces.Dict({k: env.observation_space[k] for k in keys})

    def observation(self, observation: dict) -> dict:
        return {k: observation[k] for k in self.keys}


def make_env(config: TrainConfig, subtasks=None, **env_kwargs) -> Callable[[], gym.Env]:
    scene, task = config.scene_and_task()

    def thunk() -> gym.Env:
        env = make_reward_env(
            scene,
            task=task,
            reward=config.reward,
            shield=config.shield,
            gamma=config.discount,
            observe_subtask=config.observe_subtask,
            navigation=config.navigation,
            idle_penalty=config.idle_penalty,
            subtasks=subtasks,
            max_steps=config.max_steps,
            **env_kwargs,
        )
        env = PolicyObservation(env)
        return Monitor(env, info_keywords=MONITOR_KEYS)

    return thunk


def make_vec_env(config: TrainConfig, subtasks=None) -> DummyVecEnv:
    vec_env = DummyVecEnv([make_env(config, subtasks) for _ in range(config.procs)])
    vec_env.seed(config.seed)
    return vec_env
