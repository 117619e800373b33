"""The training algorithms by name: the seam where another backend plugs in.

Holds:
    Backend -- an algorithm: its SB3 class (imported when first used), its policy name, and
        whether the policy has memory.
    BACKENDS -- recurrent-ppo (PPO + LSTM trained on chunks of ``recurrence`` steps, as
        torch-ac trains the paper's policy: :mod:`taskdecomp.train.recurrent`),
        recurrent-ppo-segment (sb3-contrib's RecurrentPPO, which backpropagates through whole
        rollout segments; the trainer of the published studies) and ppo (SB3's PPO, no memory,
        for the observation with the sub-task index).
    backend_of -- the Backend of a config's ``algorithm``.

A backend is any SB3-API algorithm: ``cls(policy, env, **hyperparameters)``, ``learn`` with
callbacks, ``save``/``load`` and ``predict(obs, state, episode_start, deterministic)``,
which SB3 gives recurrent and feed-forward policies alike.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

__all__ = ["BACKENDS", "Backend", "backend_of"]


@dataclass(frozen=True)
class Backend:
    name: str
    algorithm: str  # "module:Class"
    policy: str
    recurrent: bool
    #: whether it takes ``recurrence`` (the chunk length of truncated BPTT)
    chunked: bool = False

    @property
    def cls(self):
        module, _, name = self.algorithm.partition(":")
        return getattr(importlib.import_module(module), name)


BACKENDS: dict[str, Backend] = {
    backend.name: backend
    for backend in (
        Backend(
            "recurrent-ppo",
            "taskdecomp.train.recurrent:TruncatedRecurrentPPO",
            "MultiInputLstmPolicy",
            True,
            chunked=True,
        ),  # fmt: skip
        Backend("recurrent-ppo-segment", "sb3_contrib:RecurrentPPO", "MultiInputLstmPolicy", True),
        Backend("ppo", "stable_baselines3:PPO", "MultiInputPolicy", False),
    )
}


def backend_of(config) -> Backend:
    return BACKENDS[config.algorithm]
