"""The training envs: the reward env of a run's Problem, with the wrapper stack written out.

Holds:
    PolicyObservation -- keeps the image (and the sub-task index) of the observation; SB3
        takes no text space, and rl-starter-files' network reads the image alone.
    make_env -- a thunk for a vector env: reward env (+ add-ons) -> PolicyObservation ->
        Monitor.
    make_vec_env -- ``procs`` envs seeded ``seed, seed + 1, ...``, in one process or in
        rollout worker processes (:mod:`taskdecomp.train.workers`).
    vec_env_of -- env thunks -> DummyVecEnv, or RolloutVecEnv for more than one worker.
"""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym
from gymnasium import spaces
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv

from taskdecomp.reward import make_reward_env
from taskdecomp.train.config import TrainConfig

__all__ = ["PolicyObservation", "make_env", "make_vec_env", "vec_env_of"]

MONITOR_KEYS = ("success", "subtasks_done")


class PolicyObservation(gym.ObservationWrapper):
    """{image, direction, mission[, subtask]} -> {image[, subtask]}."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        space = env.observation_space
        assert isinstance(space, spaces.Dict)  # a scene env's observation
        self.keys = [k for k in ("image", "subtask") if k in space.spaces]
        self.observation_space = spaces.Dict({k: space[k] for k in self.keys})

    def observation(self, observation: dict) -> dict:
        return {k: observation[k] for k in self.keys}


def make_env(config: TrainConfig, problem, **env_kwargs) -> Callable[[], gym.Env]:
    """A thunk making one training env of ``problem`` (:class:`taskdecomp.problem.Problem`)."""

    def thunk() -> gym.Env:
        env = make_reward_env(
            problem.scene,
            task=problem.task,
            reward=config.reward,
            shield=config.shield,
            gamma=config.discount,
            subtasks=problem.subtasks,
            max_steps=config.max_steps,
            **config.addon_values(),
            **env_kwargs,
        )
        env = PolicyObservation(env)
        return Monitor(env, info_keywords=MONITOR_KEYS)

    return thunk


def make_vec_env(config: TrainConfig, problem) -> VecEnv:
    """``config.procs`` envs seeded ``seed, seed + 1, ...``, in this process or in
    ``config.rollout_workers`` worker processes."""
    fns = [make_env(config, problem) for _ in range(config.procs)]
    vec_env = vec_env_of(fns, config.rollout_workers)
    vec_env.seed(config.seed)
    return vec_env


def vec_env_of(env_fns: list, workers: int = 1) -> VecEnv:
    if workers > 1:
        from taskdecomp.train.workers import RolloutVecEnv

        return RolloutVecEnv(env_fns, workers)
    return DummyVecEnv(env_fns)
