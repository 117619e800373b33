"""Checkpoints of a run, and every private attribute of SB3's that taskdecomp touches.

Holds:
    save_checkpoint -- the policy and optimizer (SB3's zip) and a pickle of the rest: the
        envs mid-episode, the last observations and LSTM states, the episode buffers, the
        update counter, the torch, numpy and Python random states, the log rows and the best
        greedy check; checkpoint.json points at the newest whole one.
    read_pointer -- checkpoint.json of a run folder, or None.
    restore -- the model and state of a checkpoint, ready to continue exactly there.
    truncate_log -- keep a CSV's header and first rows (a resumed run writes the rest again).
    set_learning_rate -- Adam's rate from now on (saved with the model).

A resumed run continues exactly where the checkpoint was: same seed, same log.
"""

from __future__ import annotations

import json
import pickle
import random
from pathlib import Path

import numpy as np
import torch

from taskdecomp.files import write_atomically, write_json

__all__ = ["read_pointer", "restore", "save_checkpoint", "set_learning_rate", "truncate_log"]


def save_checkpoint(model, run, run_dir: Path) -> None:
    """Write the checkpoint of ``run.update`` (a RunState) and point checkpoint.json at it;
    the previous one is removed only once the new one is whole."""
    folder = run_dir / "checkpoints"
    folder.mkdir(exist_ok=True)
    stem = f"update{run.update:05d}"
    write_atomically(folder / f"{stem}.zip", model.save)
    state = {
        "update": run.update,
        "elapsed": run.elapsed,
        "envs": model.get_env().unwrapped.envs if hasattr(model.get_env(), "unwrapped") else None,
        "last_obs": model._last_obs,
        "last_episode_starts": model._last_episode_starts,
        "last_lstm_states": getattr(model, "_last_lstm_states", None),
        "ep_info_buffer": model.ep_info_buffer,
        "ep_success_buffer": model.ep_success_buffer,
        "n_updates": model._n_updates,
        "rng": (torch.get_rng_state(), np.random.get_state(), random.getstate()),
        "rows": run.rows,
        "best": run.best,
    }
    write_atomically(folder / f"{stem}.pkl", lambda tmp: tmp.write_bytes(pickle.dumps(state)))
    previous = read_pointer(run_dir)
    write_json(
        run_dir / "checkpoint.json",
        {"update": run.update, "frames": model.num_timesteps, "stem": stem},
    )
    if previous and previous["stem"] != stem:
        for suffix in (".zip", ".pkl"):
            (folder / f"{previous['stem']}{suffix}").unlink(missing_ok=True)


def read_pointer(run_dir: Path) -> dict | None:
    path = run_dir / "checkpoint.json"
    return json.loads(path.read_text()) if path.is_file() else None


def restore(run_dir: Path, pointer: dict, algorithm):
    """(model, state) of the checkpoint ``pointer`` names, the random states set."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    folder = run_dir / "checkpoints"
    with open(folder / f"{pointer['stem']}.pkl", "rb") as handle:
        state = pickle.load(handle)
    envs = state["envs"]
    vec_env = DummyVecEnv([(lambda env=env: env) for env in envs])  # type: ignore[misc]
    model = algorithm.load(folder / f"{pointer['stem']}.zip", env=vec_env, device="cpu")
    model._last_obs = state["last_obs"]
    model._last_episode_starts = state["last_episode_starts"]
    if state["last_lstm_states"] is not None:
        model._last_lstm_states = state["last_lstm_states"]
    model.ep_info_buffer, model.ep_success_buffer = (
        state["ep_info_buffer"],
        state["ep_success_buffer"],
    )
    model._n_updates = state["n_updates"]
    vec_env._reset_seeds()  # load re-seeds the vec env; its envs already hold their state
    torch_state, numpy_state, python_state = state["rng"]
    torch.set_rng_state(torch_state)
    np.random.set_state(numpy_state)
    random.setstate(python_state)
    return model, state


def truncate_log(path: Path, rows: int) -> None:
    """Keep the header and the first ``rows`` rows of a CSV."""
    lines = path.read_text().splitlines(keepends=True)
    write_atomically(path, lambda tmp: tmp.write_text("".join(lines[: rows + 1])))


def set_learning_rate(model, rate: float) -> None:
    """Adam's learning rate is ``rate`` from the next optimisation on, for good: the model
    saves the rate, so a resumed run keeps it."""
    model.learning_rate = rate
    model._setup_lr_schedule()
