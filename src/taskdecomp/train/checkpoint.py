"""Checkpoints of a run as versioned data, and every private attribute of SB3's that
taskdecomp touches.

Holds:
    FORMAT -- the checkpoint format this taskdecomp writes and reads.
    save_checkpoint -- ``checkpoints/updateNNNNN.json`` (the format, the run's config, the
        counters, the log rows, the best greedy check, the solved guard's state, the random
        states, each env's episode record) and ``updateNNNNN.pt`` (its tensors: the policy's
        and Adam's state dicts, the last observations and LSTM states, the guard's kept
        policies); checkpoint.json points at the newest whole one.
    read_pointer -- checkpoint.json of a run folder, checked, or None.
    restore -- the run rebuilt from its config and its checkpoint's state put into it.
    save_policy -- a policy zip (model.zip, best_model.zip, last_model.zip): SB3's, that
        plain SB3 loads without taskdecomp.
    load_policy -- such a zip read into the run's model without unpickling anything.
    truncate_log -- keep a CSV's header and first rows (a resumed run writes the rest again).
    set_learning_rate -- Adam's rate from now on (kept in the checkpoint).
    clear_memory -- the LSTM states the next rollout starts from set to zeros.

A checkpoint holds no object: JSON, and tensors that ``torch.load(weights_only=True)`` reads
(:mod:`taskdecomp.train.plain`).
On resume the envs and the model are built again from the run's config, as a new run builds
them, and the state is loaded into them: the envs by replaying their current episodes
(:mod:`taskdecomp.train.replay`), the model by ``load_state_dict``. A class or an attribute
renamed since the checkpoint changes nothing; a change of what the state holds is a new
FORMAT. A checkpoint of another format, or a pickled one of an older taskdecomp (the
format before this one), is refused: the run is started again with --force.

The policy zips written for users are SB3's: ``PPO.load`` or sb3-contrib's
``RecurrentPPO.load`` reads them in a Python without taskdecomp (the policy class named is
SB3's own, the network's features extractor is stored by value). taskdecomp reads only their
tensors (SB3's ``set_parameters``, ``torch.load(weights_only=True)``) into a model built from
the run's config.json and problem.json, and the counters from the zip's JSON.

A resumed run continues exactly where the checkpoint was: same seed, same log.
"""

from __future__ import annotations

import json
import pickle
import random
import sys
import zipfile
from collections import deque
from collections.abc import Callable
from dataclasses import fields
from pathlib import Path
from typing import Any

import numpy as np
import torch

from taskdecomp.errors import TaskdecompError
from taskdecomp.files import write_atomically, write_json
from taskdecomp.train.guard import Guard
from taskdecomp.train.plain import from_plain, to_plain
from taskdecomp.train.replay import ReplayError, records_of, replayed

__all__ = [
    "FORMAT",
    "CheckpointError",
    "clear_memory",
    "load_policy",
    "read_pointer",
    "restore",
    "save_checkpoint",
    "save_policy",
    "set_learning_rate",
    "truncate_log",
]

#: the checkpoint format: 2 is JSON + tensors (1, unnumbered, was a pickle)
FORMAT = 2
PARTS = (".json", ".pt")
_AGAIN = "start the run again with --force"
#: what a checkpoint's state holds
_KEYS = ("config", "update", "frames", "elapsed", "n_updates", "learning_rate", "policy",
         "optimizer", "last_obs", "last_episode_starts", "last_lstm_states", "ep_info_buffer",
         "ep_success_buffer", "rng", "rows", "best", "guard", "envs")  # fmt: skip


class CheckpointError(TaskdecompError):
    """A checkpoint or log that is missing, damaged or foreign: never trained over silently."""


def save_checkpoint(model, run, run_dir: Path) -> None:
    """Write the checkpoint of ``run.update`` (a RunState) and point checkpoint.json at it;
    the previous one is removed only once the new one is whole."""
    folder = run_dir / "checkpoints"
    folder.mkdir(exist_ok=True)
    stem = f"update{run.update:05d}"
    lstm = getattr(model, "_last_lstm_states", None)
    rate = model.learning_rate
    state = {
        "format": FORMAT,
        "config": run.config.to_dict(),
        "update": run.update,
        "frames": model.num_timesteps,
        "elapsed": run.elapsed,
        "n_updates": model._n_updates,
        "learning_rate": float(rate) if isinstance(rate, int | float) else None,
        "policy": model.policy.state_dict(),
        "optimizer": model.policy.optimizer.state_dict(),
        "last_obs": model._last_obs,
        "last_episode_starts": model._last_episode_starts,
        "last_lstm_states": None if lstm is None else [*lstm.pi, *lstm.vf],
        "ep_info_buffer": list(model.ep_info_buffer),
        "ep_success_buffer": list(model.ep_success_buffer),
        "rng": {
            "torch": torch.get_rng_state(),
            "numpy": np.random.get_state(),
            "python": random.getstate(),
        },  # fmt: skip
        "rows": run.rows,
        "best": run.best,
        "guard": {f.name: getattr(run.guard, f.name) for f in fields(Guard)},
        "envs": records_of(model.get_env()),
    }
    tensors: dict[str, torch.Tensor] = {}
    document = to_plain(state, tensors)
    write_atomically(folder / f"{stem}.pt", lambda tmp: torch.save(tensors, tmp))
    write_atomically(folder / f"{stem}.json", lambda tmp: tmp.write_text(json.dumps(document)))
    previous = read_pointer(run_dir)
    write_json(
        run_dir / "checkpoint.json",
        {"format": FORMAT, "update": run.update, "frames": model.num_timesteps, "stem": stem},
    )
    if previous and previous["stem"] != stem:
        for suffix in PARTS:
            (folder / f"{previous['stem']}{suffix}").unlink(missing_ok=True)


def read_pointer(run_dir: Path) -> dict | None:
    """checkpoint.json, checked: of this FORMAT, naming an update and a checkpoint whose
    files are there."""
    path = run_dir / "checkpoint.json"
    if not path.is_file():
        return None
    try:
        pointer = json.loads(path.read_text())
        stem, update = pointer["stem"], pointer["update"]
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise CheckpointError(f"{path} is damaged ({error}); {_AGAIN}") from error
    version = pointer.get("format")
    if version is None:
        raise CheckpointError(
            f"{path}: the checkpoint was written by an older taskdecomp (a pickle, which this "
            f"one does not read); {_AGAIN}"
        )
    if version != FORMAT:
        raise CheckpointError(
            f"{path}: a checkpoint of format {version!r}, which this taskdecomp (format "
            f"{FORMAT}) does not read; resume it with the taskdecomp that wrote it, or {_AGAIN}"
        )
    folder = run_dir / "checkpoints"
    missing = [f"{stem}{s}" for s in PARTS if not (folder / f"{stem}{s}").is_file()]
    if not isinstance(update, int) or missing:
        raise CheckpointError(
            f"{path} points at checkpoint files that are not there ({', '.join(missing)}); {_AGAIN}"
        )
    return pointer


def _read(folder: Path, stem: str) -> dict:
    """The state of checkpoint ``stem``, its arrays in place; CheckpointError naming the
    file that is damaged or of another format."""
    path = folder / f"{stem}.json"
    try:
        document = json.loads(path.read_text())
        version = document.get("format") if isinstance(document, dict) else None
    except (OSError, ValueError) as error:
        raise CheckpointError(f"{path}: the checkpoint is damaged ({error}); {_AGAIN}") from error
    if version != FORMAT:
        raise CheckpointError(
            f"{path}: a checkpoint of format {version!r}, which this taskdecomp (format "
            f"{FORMAT}) does not read; {_AGAIN}"
        )
    try:
        missing = [key for key in _KEYS if key not in document]
        if missing:
            raise KeyError(f"it holds no {', '.join(missing)}")
    except KeyError as error:
        raise CheckpointError(f"{path}: the checkpoint is damaged ({error}); {_AGAIN}") from error
    path = folder / f"{stem}.pt"
    try:
        tensors = torch.load(path, map_location="cpu", weights_only=True)
        if not isinstance(tensors, dict) or not all(
            isinstance(t, torch.Tensor) for t in tensors.values()
        ):
            raise TypeError("not a dict of tensors")
        state = from_plain(document, tensors)
        state["guard"] = Guard(**state["guard"])
        return state
    except (OSError, EOFError, RuntimeError, ValueError, KeyError, TypeError,
            pickle.UnpicklingError) as error:  # fmt: skip
        raise CheckpointError(
            f"{path}: the checkpoint is damaged ({type(error).__name__}: {error}); {_AGAIN}"
        ) from error


def restore(run_dir: Path, pointer: dict, config, problem, build: Callable[[Any], Any]):
    """(model, state) of the checkpoint ``pointer`` names: the envs made by the config's
    thunks and replayed, stepped by ``config.rollout_workers`` processes; the model
    ``build(vec_env)`` with the state loaded; the random states set."""
    from taskdecomp.train.envs import env_factory, vec_env_of

    folder = run_dir / "checkpoints"
    state = _read(folder, pointer["stem"])
    where = folder / f"{pointer['stem']}.json"
    try:
        envs = replayed([env_factory(config, problem) for _ in state["envs"]], state["envs"])
        _check_replay(envs, state["last_obs"])
    except (ReplayError, KeyError, TypeError, ValueError) as error:
        raise CheckpointError(
            f"{where}: its envs do not replay to where they were ({error}): the run's envs "
            f"changed since; {_AGAIN}"
        ) from error
    vec_env = vec_env_of([(lambda env=env: env) for env, _ in envs], config.rollout_workers)
    model = build(vec_env)
    try:
        model.policy.load_state_dict(state["policy"])
        model.policy.optimizer.load_state_dict(state["optimizer"])
    except (KeyError, TypeError, ValueError, RuntimeError) as error:
        model.get_env().close()
        raise CheckpointError(
            f"{where}: its policy is not the network this run builds ({error}); {_AGAIN}"
        ) from error
    model.num_timesteps, model._n_updates = state["frames"], state["n_updates"]
    if state["learning_rate"] is not None:
        set_learning_rate(model, state["learning_rate"])
    model._last_obs = state["last_obs"]
    model._last_episode_starts = state["last_episode_starts"]
    if state["last_lstm_states"] is not None:
        h_pi, c_pi, h_vf, c_vf = state["last_lstm_states"]
        model._last_lstm_states = type(model._last_lstm_states)((h_pi, c_pi), (h_vf, c_vf))
    model.ep_info_buffer = deque(state["ep_info_buffer"], maxlen=model._stats_window_size)
    model.ep_success_buffer = deque(state["ep_success_buffer"], maxlen=model._stats_window_size)
    vec_env._reset_seeds()  # the model's seeding is for a new run's first reset
    rng = state["rng"]
    torch.set_rng_state(rng["torch"])
    np.random.set_state(rng["numpy"])
    random.setstate(rng["python"])
    return model, state


def _check_replay(envs: list, last_obs: dict[str, np.ndarray]) -> None:
    """ValueError unless each env's replayed observation is the checkpoint's (the model's
    image is the env's transposed, channels first)."""
    for index, (_, obs) in enumerate(envs):
        for key, saved in last_obs.items():
            mine = np.asarray(obs[key])
            if saved[index].shape != mine.shape and mine.ndim == 3:
                mine = np.moveaxis(mine, -1, 0)
            if not np.array_equal(saved[index], mine):
                raise ValueError(f"env {index}'s observation '{key}' differs")


def save_policy(model, path: Path) -> None:
    """``model``'s policy zip at ``path`` (written whole or not at all), SB3's own save, that
    plain SB3 loads in a Python without taskdecomp: the policy class it names is the first
    of SB3's (or sb3-contrib's) that ours derives from, with the same parameters, and the
    classes of taskdecomp's in the policy's arguments (the network's features extractor) are
    stored by value."""
    import cloudpickle

    ours = model.policy_class
    plain = next(c for c in ours.__mro__ if not c.__module__.startswith("taskdecomp"))
    modules = {
        sys.modules[value.__module__]
        for value in model.policy_kwargs.values()
        if isinstance(value, type) and value.__module__.startswith("taskdecomp")
    }
    model.policy_class = plain
    for module in modules:
        cloudpickle.register_pickle_by_value(module)
    try:
        write_atomically(path, model.save)
    finally:
        model.policy_class = ours
        for module in modules:
            cloudpickle.unregister_pickle_by_value(module)


def load_policy(path: Path, build: Callable[[], Any]):
    """The policy zip at ``path`` in the model ``build()`` makes (the run's): its tensors
    loaded, and the zip's update and frame counts."""
    model = build()
    try:
        model.set_parameters(str(path), exact_match=True, device="cpu")
        with zipfile.ZipFile(path) as archive:
            data = json.loads(archive.read("data"))
    except (OSError, EOFError, ValueError, KeyError, RuntimeError, zipfile.BadZipFile,
            pickle.UnpicklingError) as error:  # fmt: skip
        model.get_env().close()
        raise CheckpointError(
            f"{path}: not a readable policy ({type(error).__name__}: {error}); train the run "
            "again with --force to write it"
        ) from error
    for name in ("num_timesteps", "_n_updates"):
        if isinstance(data.get(name), int):
            setattr(model, name, data[name])
    if isinstance(data.get("learning_rate"), float):
        set_learning_rate(model, data["learning_rate"])
    return model


def truncate_log(path: Path, rows: int) -> None:
    """Keep the header and the first ``rows`` rows of a CSV, its line endings as written (the
    csv module's \r\n), so that the rows a resumed run appends match them."""
    with open(path, newline="") as handle:
        lines = handle.read().splitlines(keepends=True)
    if len(lines) < rows + 1:
        raise CheckpointError(
            f"{path} has {max(len(lines) - 1, 0)} rows but the checkpoint is of update {rows}: "
            f"the log is damaged; {_AGAIN}"
        )

    def write(tmp: Path) -> None:
        with open(tmp, "w", newline="") as handle:
            handle.write("".join(lines[: rows + 1]))

    write_atomically(path, write)


def set_learning_rate(model, rate: float) -> None:
    """Adam's learning rate is ``rate`` from the next optimisation on, for good: the
    checkpoint keeps the rate, so a resumed run keeps it."""
    model.learning_rate = rate
    model._setup_lr_schedule()


def clear_memory(model) -> None:
    """The LSTM states the next rollout starts from (the policy's and the critic's, every
    env's) are zeros, as at an episode's start; the episodes themselves go on."""
    states = model._last_lstm_states
    model._last_lstm_states = type(states)(
        tuple(torch.zeros_like(s) for s in states.pi), tuple(torch.zeros_like(s) for s in states.vf)
    )
