"""The training envs: the reward env of a run's Problem, with the wrapper stack written out.

Holds:
    PolicyObservation -- keeps the image (and the sub-task index) of the observation; SB3
        takes no text space, and rl-starter-files' network reads the image alone.
    env_factory -- a thunk for a vector env: reward env (+ add-ons) -> PolicyObservation ->
        Monitor.
    plan_env -- that env over a task planned elsewhere: the env a run's policy acts in for
        any plan (the executor's and an any-command run's, one code path).
    make_vec_env -- ``n_envs`` envs seeded ``seed, seed + 1, ...``, in one process or in
        rollout worker processes (:mod:`taskdecomp.train.workers`), each recorded for the
        checkpoints (:mod:`taskdecomp.train.replay`).
    InfoCopyVecEnv -- DummyVecEnv without the deep copy of the infos.
    vec_env_of -- env thunks -> InfoCopyVecEnv, or RolloutVecEnv for more than one worker.
"""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv

from taskdecomp.train.config import TrainConfig
from taskdecomp.train.network import vector_keys
from taskdecomp.train.replay import EpisodeRecord

__all__ = [
    "InfoCopyVecEnv",
    "PolicyObservation",
    "env_factory",
    "make_vec_env",
    "plan_env",
    "vec_env_of",
]

MONITOR_KEYS = ("success", "subtasks_done")


class PolicyObservation(gym.ObservationWrapper):
    """{image, direction, mission[, subtask][, vectors: target, kind, route, ...]} -> the
    same less direction and mission: what the policy's network reads."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        space = env.observation_space
        assert isinstance(space, spaces.Dict)  # a scene env's observation
        self.keys = [k for k in ("image", "subtask") if k in space.spaces] + vector_keys(space)
        self.observation_space = spaces.Dict({k: space[k] for k in self.keys})

    def observation(self, observation: dict) -> dict:
        return {k: observation[k] for k in self.keys}


def env_factory(
    config: TrainConfig, problem, evaluation: bool = False, **env_kwargs
) -> Callable[[], gym.Env]:
    """A thunk making one training env of ``problem`` (:class:`taskdecomp.problem.Problem`);
    for ``evaluation``, every episode from the scene's start (no plan starts)."""
    addons = config.addon_values()
    if evaluation:
        addons["plan_starts"] = 0.0
    keys = MONITOR_KEYS + (("plan_start",) if addons["plan_starts"] else ())

    def thunk() -> gym.Env:
        env = problem.reward_env(
            reward=config.reward,
            shield=config.shield,
            gamma=config.gamma,
            max_steps=config.max_steps,
            **addons,
            **env_kwargs,
        )
        env = PolicyObservation(env)
        return Monitor(env, info_keywords=keys)

    return thunk


def plan_env(
    config: TrainConfig,
    scene,
    task,
    subtasks,
    spec=None,
    max_steps: int | None = None,
    **env_kwargs,
) -> gym.Env:
    """The evaluation env of ``config`` (its reward, shield, add-ons, the policy's observation,
    the monitor: :func:`env_factory`) over ``scene`` (a Scene), ``task`` and ``spec``, its
    reward core following ``subtasks``, a plan made elsewhere (the sub-tasks are the env's
    for good: a re-plan makes a new env); ``max_steps`` in place of the config's, and
    ``env_kwargs`` the scene env's (``render_mode``)."""
    import dataclasses

    from taskdecomp.problem import Problem

    problem = Problem(scene=scene, scene_ref=scene.name, scene_sha256="", task=task,
                      commands=(), subtasks=tuple(subtasks), shield=config.shield_on,
                      optimum={}, spec=spec)  # fmt: skip
    if max_steps is not None:
        config = dataclasses.replace(config, max_steps=max_steps)
    return env_factory(config, problem, evaluation=True, **env_kwargs)()


def make_vec_env(config: TrainConfig, problem) -> VecEnv:
    """``config.n_envs`` envs seeded ``seed, seed + 1, ...``, in this process or in
    ``config.rollout_workers`` worker processes; each in an EpisodeRecord (its state in a
    checkpoint)."""
    fns = [_recorded(env_factory(config, problem)) for _ in range(config.n_envs)]
    vec_env = vec_env_of(fns, config.rollout_workers)
    vec_env.seed(config.seed)
    return vec_env


def _recorded(thunk: Callable[[], gym.Env]) -> Callable[[], gym.Env]:
    return lambda: EpisodeRecord(thunk())


class InfoCopyVecEnv(DummyVecEnv):
    """SB3's DummyVecEnv, handing back a copy of each step's info dicts rather than a deep
    copy: the wrappers build a new info dict (and a new observation) at every step, so
    nothing inside is shared with a later step, and the deep copy was a tenth of a training
    step's time. The steps, resets and observations are DummyVecEnv's."""

    def step_wait(self):
        for index, env in enumerate(self.envs):
            obs, reward, terminated, truncated, info = env.step(self.actions[index])
            self.buf_rews[index], self.buf_infos[index] = reward, info
            self.buf_dones[index] = terminated or truncated
            info["TimeLimit.truncated"] = truncated and not terminated
            if self.buf_dones[index]:
                info["terminal_observation"] = obs
                obs, self.reset_infos[index] = env.reset()
            self._save_obs(index, obs)
        infos = [dict(info) for info in self.buf_infos]
        return self._obs_from_buf(), np.copy(self.buf_rews), np.copy(self.buf_dones), infos


def vec_env_of(env_fns: list, workers: int = 1) -> VecEnv:
    if workers > 1:
        from taskdecomp.train.workers import RolloutVecEnv

        return RolloutVecEnv(env_fns, workers)
    return InfoCopyVecEnv(env_fns)
