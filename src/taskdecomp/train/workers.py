"""Rollouts on every core: worker processes that each step a group of the envs with a copy of
the policy.

Holds:
    RolloutVecEnv -- an SB3 VecEnv whose envs live in ``workers`` forked processes, each a
        DummyVecEnv over a contiguous group with a copy of the policy; ``rollout`` collects a
        whole rollout there (the policy's weights sent first), the update stays in the main
        process.
    rollout_seed -- the seed of a worker's action sampling in one rollout.

Why: SB3 steps its envs and its policy in turn; stepping the envs alone in other processes
(SB3's SubprocVecEnv, or groups of envs) was slower on two cores than one process, the env
being cheap beside the pipe round trip (bench/trainer_fps.py). A worker with the policy runs
the whole loop of its envs, and the workers run side by side.

A run with workers is reproducible: a worker samples its actions from a seed made of the
run's seed, the update and the worker's place, and everything a rollout starts from (the last
observations, episode starts, LSTM states) is the main process's and goes in its checkpoint.
Its log differs from the one-process run of the same seed (the actions are sampled from other
random streams), so ``rollout_workers`` is part of a run's identity.
"""

from __future__ import annotations

import multiprocessing as mp
import os
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import torch
from sb3_contrib.common.recurrent.type_aliases import RNNStates
from stable_baselines3.common.utils import obs_as_tensor
from stable_baselines3.common.vec_env import VecEnv, VecTransposeImage

__all__ = ["RolloutVecEnv", "rollout_seed"]

#: how often an idle worker looks whether the main process is still there
_PARENT_CHECK_SECONDS = 2.0

CPU = torch.device("cpu")


def rollout_seed(seed: int, update: int, worker: int) -> int:
    return (seed * 1_000_003 + update * 1_009 + worker) % 2**63


def _collect(venv, policy, data: dict) -> dict:
    """One rollout of ``data["steps"]`` steps from the state the main process sent."""
    torch.manual_seed(data["seed"])
    policy.set_training_mode(False)
    obs, starts, (h_pi, c_pi, h_vf, c_vf) = data["obs"], data["starts"], data["states"]
    states = RNNStates((h_pi, c_pi), (h_vf, c_vf))
    steps, gamma = data["steps"], data["gamma"]
    out: dict[str, Any] = {"obs": {k: [] for k in obs}, "states": [], "infos": [], "dones": []}
    for name in ("actions", "rewards", "starts", "values", "log_probs"):
        out[name] = []
    for _ in range(steps):
        with torch.no_grad():
            episode_starts = torch.tensor(starts, dtype=torch.float32)
            actions, values, log_probs, new_states = policy(
                obs_as_tensor(obs, CPU), states, episode_starts
            )
        actions = actions.numpy()
        new_obs, rewards, dones, infos = venv.step(actions)
        for index, done in enumerate(dones):
            # a time-out is bootstrapped with the value of its last observation (as SB3)
            info = infos[index]
            if (
                done
                and info.get("terminal_observation") is not None
                and info.get("TimeLimit.truncated", False)
            ):
                terminal = policy.obs_to_tensor(info["terminal_observation"])[0]
                with torch.no_grad():
                    state = (new_states.vf[0][:, index : index + 1, :].contiguous(),
                             new_states.vf[1][:, index : index + 1, :].contiguous())  # fmt: skip
                    value = policy.predict_values(terminal, state, torch.zeros(1))[0]
                rewards[index] += gamma * value
        for key in obs:
            out["obs"][key].append(obs[key])
        out["actions"].append(actions.reshape(-1, 1))
        out["rewards"].append(rewards)
        out["starts"].append(starts)
        out["values"].append(values.flatten().numpy())
        out["log_probs"].append(log_probs.numpy())
        out["states"].append(tuple(s.numpy() for s in (*states.pi, *states.vf)))
        out["infos"].append([{k: v for k, v in i.items() if k != "terminal_observation"}
                             for i in infos])  # fmt: skip
        out["dones"].append(dones)
        obs, starts, states = new_obs, dones, new_states
    with torch.no_grad():
        last_values = policy.predict_values(
            obs_as_tensor(obs, CPU), states.vf, torch.tensor(starts, dtype=torch.float32)
        )
    out["last"] = {"obs": obs, "starts": starts, "values": last_values.flatten().numpy(),
                   "states": tuple(s for s in (*states.pi, *states.vf))}  # fmt: skip
    return out


def _serve(remote, env_fns, policy, inherited) -> None:
    torch.set_num_threads(1)
    from taskdecomp.train.envs import InfoCopyVecEnv

    for end in inherited:  # the main process's ends of the earlier workers' pipes
        end.close()
    parent = os.getppid()
    envs = InfoCopyVecEnv(env_fns)
    venv = VecTransposeImage(envs)
    while True:
        # a main process killed outright (SIGKILL, the OOM killer) sends no close: the worker
        # sees it gone (adopted by another parent) and ends rather than wait forever
        if not remote.poll(_PARENT_CHECK_SECONDS):
            if os.getppid() != parent:
                break
            continue
        try:
            command, data = remote.recv()
        except (EOFError, KeyboardInterrupt):
            break
        if command == "rollout":
            policy.load_state_dict(data.pop("weights"))
            remote.send(_collect(venv, policy, data))
        elif command == "reset":
            envs._seeds, envs._options = data
            remote.send((envs.reset(), envs.reset_infos))
        elif command == "call":
            name, args, kwargs = data
            remote.send(getattr(envs, name)(*args, **kwargs))
        elif command == "envs":
            remote.send(envs.envs)
        elif command == "close":
            venv.close()
            remote.close()
            break


class RolloutVecEnv(VecEnv):
    """``env_fns`` in ``workers`` forked processes, each with a copy of ``policy`` (groups
    in env order). Its observations are the envs' own (SB3 wraps it for the image)."""

    def __init__(self, env_fns: Sequence[Callable], workers: int, policy=None) -> None:
        groups = np.array_split(np.arange(len(env_fns)), max(1, min(workers, len(env_fns))))
        self.groups = [list(map(int, g)) for g in groups]
        self.env_fns, self.policy = list(env_fns), policy
        self.remotes: list = []
        self.processes: list = []
        self.closed = False
        probe = env_fns[0]()
        self._render_mode = getattr(probe, "render_mode", None)
        super().__init__(len(env_fns), probe.observation_space, probe.action_space)
        probe.close()

    def start(self, policy) -> None:
        """Fork the workers, each with a copy of ``policy`` (its weights are sent with every
        rollout)."""
        context = mp.get_context("fork")
        for group in self.groups:
            parent, child = context.Pipe()
            process = context.Process(
                target=_serve,
                args=(child, [self.env_fns[i] for i in group], policy, list(self.remotes)),
                daemon=True,
            )
            process.start()
            child.close()
            self.remotes.append(parent)
            self.processes.append(process)

    def _each(self, command: str, data_of: Callable[[list[int]], Any]) -> list:
        for remote, group in zip(self.remotes, self.groups, strict=True):
            remote.send((command, data_of(group)))
        return [remote.recv() for remote in self.remotes]

    def rollout(self, policy, steps: int, gamma: float, seed: int, update: int, obs, starts,
                states: RNNStates) -> list[dict]:  # fmt: skip
        """Each worker's rollout from these observations, episode starts and LSTM states."""
        weights = {k: v.detach().clone() for k, v in policy.state_dict().items()}
        flat = (*states.pi, *states.vf)
        return self._each("rollout", lambda g: {
            "weights": weights, "steps": steps, "gamma": gamma,
            "seed": rollout_seed(seed, update, self.groups.index(g)),
            "obs": {k: v[g[0] : g[-1] + 1] for k, v in obs.items()},
            "starts": starts[g[0] : g[-1] + 1],
            "states": tuple(s[:, g[0] : g[-1] + 1].contiguous() for s in flat),
        })  # fmt: skip

    def step_async(self, actions: np.ndarray) -> None:
        raise NotImplementedError("a RolloutVecEnv collects whole rollouts (rollout)")

    def step_wait(self):
        raise NotImplementedError("a RolloutVecEnv collects whole rollouts (rollout)")

    def reset(self):
        replies = self._each(
            "reset", lambda g: ([self._seeds[i] for i in g], [self._options[i] for i in g])
        )
        self.reset_infos = [info for _, infos in replies for info in infos]
        self._reset_seeds()
        self._reset_options()
        observations = [observations for observations, _ in replies]
        return {key: np.concatenate([o[key] for o in observations]) for key in observations[0]}

    @property
    def envs(self) -> list:
        """The envs themselves, as the workers hold them (for a checkpoint)."""
        return [env for envs in self._each("envs", lambda g: None) for env in envs]

    def _call(self, name: str, indices, *args, **kwargs) -> list:
        wanted = set(self._get_indices(indices))
        results = []
        for remote, group in zip(self.remotes, self.groups, strict=True):
            mine = [i - group[0] for i in group if i in wanted]
            remote.send(("call", (name, args, {**kwargs, "indices": mine})))
        for remote in self.remotes:
            results.extend(remote.recv())
        return results

    def get_attr(self, attr_name: str, indices=None) -> list:
        if not self.remotes and attr_name == "render_mode":  # asked before the workers start
            return [self._render_mode] * self.num_envs
        return self._call("get_attr", indices, attr_name)

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        self._call("set_attr", indices, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list:
        return self._call("env_method", indices, method_name, *method_args, **method_kwargs)

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return self._call("env_is_wrapped", indices, wrapper_class)

    def close(self) -> None:
        if self.closed:
            return
        for remote in self.remotes:
            remote.send(("close", None))
        for process in self.processes:
            process.join()
        self.closed = True
