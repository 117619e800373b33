"""Recurrent PPO with truncated backpropagation through time, as torch-ac trains the paper's
policy: rollouts cut into chunks of ``recurrence`` steps, each chunk started from the LSTM
state stored when it was collected.

Holds:
    lstm_over_chunks -- one nn.LSTM call over a batch of chunks, the state reset where an
        episode starts inside a chunk (by splitting the chunk there and packing the pieces).
    ChunkedLstmPolicy -- sb3-contrib's MultiInputLstmPolicy with that sequence pass.
    ChunkedRolloutBuffer -- sb3-contrib's recurrent buffer, sampled as shuffled chunks.
    TruncatedRecurrentPPO -- RecurrentPPO with the two above: ``recurrence`` (the chunk
        length; torch-ac's, 8, by default) and ``update_threads`` (torch's threads for the
        update alone; the rollout's forward passes over a few envs stay on one) are its new
        hyperparameters. Saving, loading and callbacks are SB3's.

Why: sb3-contrib's RecurrentPPO backpropagates through whole rollout segments (128 steps at
Table A2), cut only at episode starts, and steps its LSTM one time step at a time in Python
whenever a sequence holds an episode start, which is almost always once episodes end inside
segments. Chunks of 8 bound the sequence length, and the packing replaces the loop.
"""

from __future__ import annotations

from collections.abc import Generator, Iterator
from contextlib import contextmanager

import numpy as np
import torch
from sb3_contrib import RecurrentPPO
from sb3_contrib.common.recurrent.buffers import RecurrentDictRolloutBuffer
from sb3_contrib.common.recurrent.policies import RecurrentMultiInputActorCriticPolicy
from sb3_contrib.common.recurrent.type_aliases import (
    RecurrentDictRolloutBufferSamples,
    RNNStates,
)
from torch import nn
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence

from taskdecomp.train.workers import RolloutVecEnv

__all__ = [
    "ChunkedLstmPolicy",
    "ChunkedRolloutBuffer",
    "TruncatedRecurrentPPO",
    "lstm_over_chunks",
]


def lstm_over_chunks(
    features: torch.Tensor,
    lstm_states: tuple[torch.Tensor, torch.Tensor],
    episode_starts: torch.Tensor,
    lstm: nn.LSTM,
) -> tuple[torch.Tensor, tuple[torch.Tensor, torch.Tensor]]:
    """The LSTM over N chunks of k steps: ``features`` (N * k, f) chunk by chunk,
    ``lstm_states`` (layers, N, hidden) at each chunk's first step, ``episode_starts`` (N * k).

    A chunk whose episode starts at its first step starts from zeros; one whose episode starts
    inside it is split there, the later piece starting from zeros. The pieces go through
    the LSTM together, packed. Returns the outputs (N * k, hidden) and each chunk's last state,
    as sb3-contrib's ``_process_sequence`` does (its step-by-step loop gives the same numbers).
    """
    h0, c0 = lstm_states
    chunks = h0.shape[1]
    x = features.reshape(chunks, -1, lstm.input_size)
    k = x.shape[1]
    starts = episode_starts.reshape(chunks, k) > 0.5
    keep = (~starts[:, 0]).to(h0.dtype).view(1, chunks, 1)
    h0, c0 = h0 * keep, c0 * keep
    if k == 1 or not bool(starts[:, 1:].any()):
        out, (hn, cn) = lstm(x.transpose(0, 1), (h0, c0))
        return out.transpose(0, 1).reshape(chunks * k, -1), (hn, cn)
    begins = starts.clone()
    begins[:, 0] = True
    piece_in_chunk = begins.long().cumsum(1) - 1  # (N, k): which piece of its chunk
    pieces_per_chunk = piece_in_chunk[:, -1] + 1
    first_piece = pieces_per_chunk.cumsum(0) - pieces_per_chunk
    piece = first_piece[:, None] + piece_in_chunk  # (N, k): global piece of each step
    steps = torch.arange(k).expand(chunks, k)
    began = torch.where(begins, steps, torch.zeros_like(steps)).cummax(1).values
    position = steps - began  # each step's place in its piece
    total = int(pieces_per_chunk.sum())
    lengths = torch.bincount(piece.flatten(), minlength=total)
    padded = x.new_zeros(total, k, x.shape[2])
    padded[piece, position] = x
    layers, hidden = h0.shape[0], h0.shape[2]
    h_init = h0.new_zeros(layers, total, hidden)
    c_init = c0.new_zeros(layers, total, hidden)
    h_init[:, first_piece], c_init[:, first_piece] = h0, c0
    packed = pack_padded_sequence(padded, lengths, batch_first=True, enforce_sorted=False)
    out_packed, (hn, cn) = lstm(packed, (h_init, c_init))
    out, _ = pad_packed_sequence(out_packed, batch_first=True, total_length=k)
    last_piece = first_piece + pieces_per_chunk - 1
    return out[piece, position].reshape(chunks * k, -1), (hn[:, last_piece], cn[:, last_piece])


class ChunkedLstmPolicy(RecurrentMultiInputActorCriticPolicy):
    """MultiInputLstmPolicy whose sequence pass is :func:`lstm_over_chunks` (a rollout step
    is a batch of chunks of one step)."""

    @staticmethod
    def _process_sequence(features, lstm_states, episode_starts, lstm):
        return lstm_over_chunks(features, lstm_states, episode_starts, lstm)


class ChunkedRolloutBuffer(RecurrentDictRolloutBuffer):
    """The rollout cut into chunks of ``recurrence`` steps per env, minibatches of
    ``batch_size // recurrence`` chunks in a shuffled order (SB3's seeded NumPy)."""

    recurrence = 8

    def get(  # type: ignore[override]
        self, batch_size: int | None = None
    ) -> Generator[RecurrentDictRolloutBufferSamples, None, None]:
        assert self.full, "Rollout buffer must be full before sampling from it"
        k = self.recurrence
        n_steps, n_envs = self.buffer_size, self.n_envs
        chunks = n_envs * (n_steps // k)
        if not self.generator_ready:
            self.chunked = {
                name: self._by_chunk(getattr(self, name))
                for name in (
                    "actions",
                    "values",
                    "log_probs",
                    "advantages",
                    "returns",
                    "episode_starts",
                )  # fmt: skip
            }
            self.chunked_obs = {key: self._by_chunk(obs) for key, obs in self.observations.items()}
            # (n_steps, layers, n_envs, hidden) at each chunk's first step -> (layers, N, hidden)
            self.chunk_states = [
                getattr(self, name)[::k]
                .transpose(1, 2, 0, 3)
                .reshape(self.hidden_state_shape[1], chunks, -1)
                for name in (
                    "hidden_states_pi",
                    "cell_states_pi",
                    "hidden_states_vf",
                    "cell_states_vf",
                )  # fmt: skip
            ]
            self.generator_ready = True
        per_batch = max(1, (batch_size or n_steps * n_envs) // k)
        order = np.random.permutation(chunks)
        for start in range(0, chunks, per_batch):
            yield self._chunk_samples(order[start : start + per_batch])

    def _by_chunk(self, array: np.ndarray) -> np.ndarray:
        """(n_steps, n_envs, ...) -> (N chunks, k, ...), chunks env by env."""
        k = self.recurrence
        by_env = array.swapaxes(0, 1)
        return by_env.reshape(self.n_envs * (self.buffer_size // k), k, *array.shape[2:])

    def _chunk_samples(self, index: np.ndarray) -> RecurrentDictRolloutBufferSamples:
        def flat(array: np.ndarray) -> torch.Tensor:
            picked = array[index]
            return self.to_torch(picked.reshape(-1, *picked.shape[2:]))

        def states(h: np.ndarray, c: np.ndarray) -> tuple[torch.Tensor, torch.Tensor]:
            return (
                self.to_torch(h[:, index]).contiguous(),
                self.to_torch(c[:, index]).contiguous(),
            )

        h_pi, c_pi, h_vf, c_vf = self.chunk_states
        data = self.chunked
        return RecurrentDictRolloutBufferSamples(
            observations={key: flat(obs) for key, obs in self.chunked_obs.items()},
            actions=flat(data["actions"]),
            old_values=flat(data["values"]).flatten(),
            old_log_prob=flat(data["log_probs"]).flatten(),
            advantages=flat(data["advantages"]).flatten(),
            returns=flat(data["returns"]).flatten(),
            lstm_states=RNNStates(states(h_pi, c_pi), states(h_vf, c_vf)),
            episode_starts=flat(data["episode_starts"]).flatten(),
            mask=torch.ones(len(index) * self.recurrence, dtype=torch.float32),
        )


@contextmanager
def _unchecked_distributions() -> Iterator[None]:
    """torch.distributions without their argument checks (a tenth of a rollout step's
    forward pass): the policy's logits are finite by construction; the numbers are the same."""
    checked = torch.distributions.Distribution._validate_args
    torch.distributions.Distribution.set_default_validate_args(False)
    try:
        yield
    finally:
        torch.distributions.Distribution.set_default_validate_args(checked)


@contextmanager
def _threads(count: int) -> Iterator[None]:
    """torch's intra-op threads set to ``count`` (0: as they are), then put back."""
    before = torch.get_num_threads()
    if count:
        torch.set_num_threads(count)
    try:
        yield
    finally:
        torch.set_num_threads(before)


class TruncatedRecurrentPPO(RecurrentPPO):
    """RecurrentPPO trained on chunks of ``recurrence`` steps (truncated BPTT); with a
    :class:`~taskdecomp.train.workers.RolloutVecEnv`, its rollouts are collected by the
    worker processes."""

    policy_aliases = {"MultiInputLstmPolicy": ChunkedLstmPolicy}
    #: set by the solved guard for a rollout not to be trained on (its policy undone)
    skip_update = False

    def __init__(self, policy, env, recurrence: int = 8, update_threads: int = 0, **kwargs) -> None:
        self.recurrence = recurrence
        self.update_threads = update_threads
        super().__init__(policy, env, **kwargs)

    def learn(self, *args, **kwargs):
        with _unchecked_distributions():
            return super().learn(*args, **kwargs)

    def train(self) -> None:
        if self.skip_update:
            self.skip_update = False
            return
        # the update's batches of 256 steps are where a second core pays (results differ from
        # one thread's in the last bits, the same run to run)
        with _threads(self.update_threads):
            super().train()

    def _setup_model(self) -> None:
        super()._setup_model()
        if self.n_steps % self.recurrence or (self.batch_size or 0) % self.recurrence:
            raise ValueError(
                f"recurrence {self.recurrence} must divide the steps per env per update "
                f"({self.n_steps}) and the minibatch size ({self.batch_size})"
            )
        old = self.rollout_buffer
        assert isinstance(old, RecurrentDictRolloutBuffer)
        self.rollout_buffer = ChunkedRolloutBuffer(
            self.n_steps,
            self.observation_space,
            self.action_space,
            old.hidden_state_shape,
            self.device,
            gamma=self.gamma,
            gae_lambda=self.gae_lambda,
            n_envs=self.n_envs,
        )
        self.rollout_buffer.recurrence = self.recurrence
        workers = self.env.unwrapped if self.env is not None else None
        if isinstance(workers, RolloutVecEnv) and not workers.remotes:
            workers.start(self.policy)

    def collect_rollouts(self, env, callback, rollout_buffer, n_rollout_steps: int) -> bool:
        workers = env.unwrapped
        if not isinstance(workers, RolloutVecEnv):
            return super().collect_rollouts(env, callback, rollout_buffer, n_rollout_steps)
        self.policy.set_training_mode(False)
        rollout_buffer.reset()
        callback.on_rollout_start()
        update = self.num_timesteps // (self.n_envs * n_rollout_steps)
        assert self._last_lstm_states is not None
        parts = workers.rollout(self.policy, n_rollout_steps, self.gamma, self.seed or 0, update,
                                self._last_obs, self._last_episode_starts,
                                self._last_lstm_states)  # fmt: skip
        for step in range(n_rollout_steps):
            obs = {k: np.concatenate([p["obs"][k][step] for p in parts]) for k in parts[0]["obs"]}

            def joined(name: str, step: int = step) -> np.ndarray:
                return np.concatenate([p[name][step] for p in parts])

            states = [np.concatenate([p["states"][step][i] for p in parts], axis=1)
                      for i in range(4)]  # fmt: skip
            infos = [info for p in parts for info in p["infos"][step]]
            dones = joined("dones")
            self.num_timesteps += self.n_envs
            callback.update_locals({"infos": infos, "dones": dones})
            if not callback.on_step():
                return False
            self._update_info_buffer(infos, dones)
            h_pi, c_pi, h_vf, c_vf = (torch.from_numpy(s) for s in states)
            rollout_buffer.add(obs, joined("actions"), joined("rewards"), joined("starts"),
                               torch.from_numpy(joined("values")),
                               torch.from_numpy(joined("log_probs")),
                               lstm_states=RNNStates((h_pi, c_pi), (h_vf, c_vf)))  # fmt: skip
        last = [p["last"] for p in parts]
        self._last_obs = {k: np.concatenate([x["obs"][k] for x in last]) for k in last[0]["obs"]}
        self._last_episode_starts = np.concatenate([x["starts"] for x in last])
        h_pi, c_pi, h_vf, c_vf = (torch.cat([x["states"][i] for x in last], dim=1)
                                  for i in range(4))  # fmt: skip
        self._last_lstm_states = RNNStates((h_pi, c_pi), (h_vf, c_vf))
        values = torch.from_numpy(np.concatenate([x["values"] for x in last]))
        rollout_buffer.compute_returns_and_advantage(
            last_values=values, dones=self._last_episode_starts
        )
        callback.update_locals({"infos": infos, "dones": self._last_episode_starts})
        callback.on_rollout_end()
        return True
