"""Checkpoints of a run, and every private attribute of SB3's that taskdecomp touches.

Holds:
    save_checkpoint -- the policy and optimizer (SB3's zip) and a pickle of the rest: the
        envs mid-episode, the last observations and LSTM states, the episode buffers, the
        update counter, the torch, numpy and Python random states, the log rows, the best
        greedy check and the solved guard; checkpoint.json points at the newest whole one.
    read_pointer -- checkpoint.json of a run folder, or None.
    restore -- the model and state of a checkpoint, ready to continue exactly there.
    truncate_log -- keep a CSV's header and first rows (a resumed run writes the rest again).
    set_learning_rate -- Adam's rate from now on (saved with the model).
    clear_memory -- the LSTM states the next rollout starts from set to zeros.

A resumed run continues exactly where the checkpoint was: same seed, same log.
"""

from __future__ import annotations

import json
import pickle
import random
from pathlib import Path

import numpy as np
import torch

from taskdecomp.errors import TaskdecompError
from taskdecomp.files import write_atomically, write_json

__all__ = [
    "CheckpointError",
    "clear_memory",
    "read_pointer",
    "restore",
    "save_checkpoint",
    "set_learning_rate",
    "truncate_log",
]


class CheckpointError(TaskdecompError):
    """A checkpoint or log that is missing or damaged: never trained over silently."""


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
        # SB3 hands the policy the image as a transposed view; an unpickled array is
        # contiguous, and a conv over another memory layout rounds differently
        "last_obs_strides": {k: v.strides for k, v in model._last_obs.items()},
        "last_episode_starts": model._last_episode_starts,
        "last_lstm_states": getattr(model, "_last_lstm_states", None),
        "ep_info_buffer": model.ep_info_buffer,
        "ep_success_buffer": model.ep_success_buffer,
        "n_updates": model._n_updates,
        "rng": (torch.get_rng_state(), np.random.get_state(), random.getstate()),
        "rows": run.rows,
        "best": run.best,
        "guard": run.guard,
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
    """checkpoint.json, checked: it names an update and a checkpoint whose files are there."""
    path = run_dir / "checkpoint.json"
    if not path.is_file():
        return None
    try:
        pointer = json.loads(path.read_text())
        stem, update = pointer["stem"], pointer["update"]
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise CheckpointError(
            f"{path} is damaged ({error}); start the run again with --force"
        ) from error
    folder = run_dir / "checkpoints"
    missing = [f"{stem}{s}" for s in (".zip", ".pkl") if not (folder / f"{stem}{s}").is_file()]
    if not isinstance(update, int) or missing:
        raise CheckpointError(
            f"{path} points at checkpoint files that are not there ({', '.join(missing)}); "
            "start the run again with --force"
        )
    return pointer


def restore(run_dir: Path, pointer: dict, algorithm, workers: int = 1):
    """(model, state) of the checkpoint ``pointer`` names, the random states set, its envs
    stepped by ``workers`` processes."""
    from taskdecomp.train.envs import vec_env_of

    folder = run_dir / "checkpoints"
    try:
        with open(folder / f"{pointer['stem']}.pkl", "rb") as handle:
            state = pickle.load(handle)
        envs = state["envs"]
        vec_env = vec_env_of([(lambda env=env: env) for env in envs], workers)
        model = algorithm.load(folder / f"{pointer['stem']}.zip", env=vec_env, device="cpu")
    except Exception as error:  # a torn or foreign file: any unpickling or unzipping error
        raise CheckpointError(
            f"{folder / pointer['stem']}: the checkpoint is damaged ({type(error).__name__}: "
            f"{error}); start the run again with --force"
        ) from error
    strides = state.get("last_obs_strides", {})
    model._last_obs = {
        k: _with_strides(v, strides[k]) if k in strides else v for k, v in state["last_obs"].items()
    }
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


def _with_strides(array: np.ndarray, strides: tuple[int, ...]) -> np.ndarray:
    """``array``'s values laid out in memory as an array of ``strides`` was: axes ordered by
    stride, copied contiguously in that order, viewed back in the original order."""
    order = sorted(range(array.ndim), key=lambda axis: -strides[axis])
    laid_out = np.ascontiguousarray(array.transpose(order)).transpose(np.argsort(order))
    return laid_out if laid_out.strides == tuple(strides) else array


def truncate_log(path: Path, rows: int) -> None:
    """Keep the header and the first ``rows`` rows of a CSV, its line endings as written (the
    csv module's \r\n), so that the rows a resumed run appends match them."""
    with open(path, newline="") as handle:
        lines = handle.read().splitlines(keepends=True)
    if len(lines) < rows + 1:
        raise CheckpointError(
            f"{path} has {max(len(lines) - 1, 0)} rows but the checkpoint is of update {rows}: "
            "the log is damaged; start the run again with --force"
        )

    def write(tmp: Path) -> None:
        with open(tmp, "w", newline="") as handle:
            handle.write("".join(lines[: rows + 1]))

    write_atomically(path, write)


def set_learning_rate(model, rate: float) -> None:
    """Adam's learning rate is ``rate`` from the next optimisation on, for good: the model
    saves the rate, so a resumed run keeps it."""
    model.learning_rate = rate
    model._setup_lr_schedule()


def clear_memory(model) -> None:
    """The LSTM states the next rollout starts from (the policy's and the critic's, every
    env's) are zeros, as at an episode's start; the episodes themselves go on."""
    states = model._last_lstm_states
    model._last_lstm_states = type(states)(
        tuple(torch.zeros_like(s) for s in states.pi), tuple(torch.zeros_like(s) for s in states.vf)
    )
