"""Training a policy on a reward env: PPO + LSTM at Table A2 (truncated BPTT, or
sb3-contrib's whole-segment RecurrentPPO), or plain PPO on the observation with the sub-task
index.

Holds:
    train -- one run in its own folder: config.json, problem.json (what it trained on),
        log.csv (a row per update), TensorBoard events, checkpoints every ``save_interval``
        updates, the run's policy (model.zip) and summary.json; with ``eval_interval``,
        eval.csv (a greedy check every that many updates) and best_model.zip, which
        ``keep_best`` makes the run's policy. ``resume=True`` continues a killed run from
        its last checkpoint.
    load_model -- a finished run's config and model.
    check_run_folder -- what train refuses of a run's folder (nothing to resume, a folder in
        the way), said before the task is resolved.
    RunError -- a run folder that exists, or has nothing to resume.

The jobs during training are callbacks (:mod:`taskdecomp.train.callbacks`), the checkpoint
is :mod:`taskdecomp.train.checkpoint`, the rollouts :mod:`taskdecomp.train.evaluation`, the
algorithms :mod:`taskdecomp.train.backends`.
"""

from __future__ import annotations

import csv
import glob
import shutil
from pathlib import Path

import torch
from stable_baselines3.common.logger import configure

from taskdecomp.errors import TaskdecompError
from taskdecomp.files import RunLock, named, write_atomically, write_json
from taskdecomp.train.backends import backend_of
from taskdecomp.train.callbacks import EVAL_COLUMNS, RunState, callbacks_for
from taskdecomp.train.checkpoint import (
    load_policy,
    read_pointer,
    restore,
    save_policy,
    truncate_log,
)
from taskdecomp.train.config import SB3_ARGUMENTS, TrainConfig, read_run_config
from taskdecomp.train.envs import env_factory, make_vec_env, vec_env_of
from taskdecomp.train.evaluation import GreedyCheck, evaluate
from taskdecomp.train.metrics import LOG_COLUMNS, frames_to_solve, solved_for

__all__ = [
    "EVAL_COLUMNS",
    "GreedyCheck",
    "RunError",
    "check_run_folder",
    "evaluate",
    "load_model",
    "train",
]


class RunError(TaskdecompError):
    """A run folder in the way, or a resume with nothing to resume."""


def _check_run_dir(config: TrainConfig, run_dir: Path, resume: bool, force: bool) -> dict | None:
    """The checkpoint to resume from (None for a new run); raises before anything is
    written or removed."""
    if resume:
        stored = run_dir / "config.json"
        if not stored.is_file():
            _refuse_changed_scene(config, run_dir)
            raise RunError(
                f"{run_dir}: nothing to resume (no config.json); start it without --resume"
            )
        old = read_run_config(run_dir)
        if old.identity() != config.identity():
            raise RunError(
                f"{run_dir}: its config.json (or its scene file) differs from this run's "
                "settings; resume with the same ones"
            )
        if (run_dir / "summary.json").is_file():
            raise RunError(f"{run_dir}: the run is finished; nothing to resume")
        # no checkpoint yet: the run starts over in its folder, which gives the same log
        return read_pointer(run_dir)
    held = _contents(run_dir)
    if held and not force:
        raise RunError(
            f"{run_dir} exists; pass --resume to continue it or --force to start it again"
        )
    if held and not (run_dir / "config.json").is_file() and not (run_dir / "log.csv").is_file():
        raise RunError(
            f"{run_dir} holds files that are not a run's ({', '.join(sorted(held)[:3])}); "
            "--force deletes only a run: move them away or choose another --runs-dir"
        )
    return None


def check_run_folder(config: TrainConfig, run_dir: Path, resume: bool, force: bool) -> None:
    """RunError for what train would refuse of ``run_dir``, before any work (train checks
    again once the run is its own)."""
    if run_dir.exists() and not run_dir.is_dir():
        raise RunError(f"{run_dir} is a file, not a run folder; choose another --runs-dir")
    if (run_dir / RunLock.NAME).is_file():  # another process training it is said first
        _locked(run_dir, wait=0.0).release()
    _check_run_dir(config, run_dir, resume, force)


def _refuse_changed_scene(config: TrainConfig, run_dir: Path) -> None:
    """A run of these very settings beside ``run_dir`` is the run to resume, but the scene
    file's text changed since (a run's folder is named by its scene's hash): say so."""
    stem = run_dir.name.rsplit("__", 1)[0]  # scene[-task]__label__seedN, without the hash
    for other in sorted(run_dir.parent.glob(f"{glob.escape(stem)}__*")):
        try:
            same = read_run_config(other).to_dict() == config.to_dict()
        except TaskdecompError:
            continue
        if same:
            raise RunError(
                f"{other}: the scene file {config.scene} changed since this run started, so "
                "it is another run; put the scene back as it was to resume, or start anew "
                "without --resume"
            )


def _contents(run_dir: Path) -> list[str]:
    """The names in a run folder, its lock left out."""
    if not run_dir.is_dir():
        return []
    return [p.name for p in run_dir.iterdir() if p.name != RunLock.NAME]


def _start_run_dir(config: TrainConfig, run_dir: Path) -> None:
    """A new run's folder, an old run's files removed (its lock kept: it is this
    process's): only once the new run can start."""
    run_dir.mkdir(parents=True, exist_ok=True)
    for name in _contents(run_dir):
        path = run_dir / name
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        else:
            path.unlink()
    write_json(run_dir / "config.json", config.to_dict())


def _remove_empty(run_dir: Path, made: Path) -> None:
    """The lock and the folders made for it, from ``run_dir`` up to ``made``, each only while
    empty (another run may have started in a runs folder made here)."""
    (run_dir / RunLock.NAME).unlink(missing_ok=True)
    folder = run_dir.absolute()
    while True:
        try:
            folder.rmdir()
        except OSError:
            return
        if folder == made:
            return
        folder = folder.parent


def _locked(run_dir: Path, wait: float = 2.0) -> RunLock:
    """The run folder's lock, taken; refused when another process trains in it."""
    if run_dir.exists() and not run_dir.is_dir():
        raise RunError(f"{run_dir} is a file, not a run folder; choose another --runs-dir")
    lock = RunLock(run_dir)
    if not lock.acquire(wait):
        raise RunError(
            f"{run_dir} is being trained by process {lock.holder()} (its lock "
            f"{lock.path}); wait for it to end or stop it, then --resume"
        )
    return lock


def _hyperparameters(config: TrainConfig) -> dict:
    from taskdecomp.train.network import policy_kwargs
    from taskdecomp.train.research import apply_research

    recurrent = backend_of(config).recurrent
    return apply_research(
        config,
        {
            **{name: getattr(config, name) for name in SB3_ARGUMENTS},  # SB3's own names
            "policy_kwargs": policy_kwargs(config.lstm_hidden_size, config.adam_eps, recurrent),
            "seed": config.seed,
            "device": "cpu",
        },
        recurrent,
    )


def _new_model(config: TrainConfig, problem, vec_env=None):
    """The run's model, on ``vec_env`` (by default the run's new envs)."""
    backend = backend_of(config)
    hyperparameters = _hyperparameters(config)
    if backend.chunked:
        hyperparameters["recurrence"] = config.recurrence
        hyperparameters["update_threads"] = config.update_threads
    if vec_env is None:
        vec_env = make_vec_env(config, problem)
    return backend.cls(backend.policy, vec_env, **hyperparameters)


def _load(config: TrainConfig, problem, path: Path):
    """A policy zip of this run in a model built as the run's, in this process."""
    return load_policy(
        path,
        lambda: _new_model(
            config, problem, vec_env_of([env_factory(config, problem)] * config.n_envs)
        ),
    )


def _write_headers(config: TrainConfig, run_dir: Path) -> None:
    with open(run_dir / "log.csv", "w", newline="") as handle:
        csv.DictWriter(handle, LOG_COLUMNS).writeheader()
    if config.eval_interval:
        with open(run_dir / "eval.csv", "w", newline="") as handle:
            csv.DictWriter(handle, EVAL_COLUMNS).writeheader()


def train(
    config: TrainConfig,
    run_dir: str | Path,
    resume: bool = False,
    force: bool = False,
    progress: bool = True,
    problem=None,
) -> dict:
    """Train one run and return its summary (frames to solve, final success, evaluation).

    ``problem`` is the config's resolved Problem (:func:`taskdecomp.problem.resolve`),
    resolved here when not given; a task no policy can complete fails before any file.
    """
    from taskdecomp.problem import resolve

    config.check()
    run_dir = Path(run_dir)
    problem = problem if problem is not None else resolve(config)
    first = run_dir.absolute()
    while not first.parent.exists():
        first = first.parent
    made = first if not first.exists() else None  # the first folder the lock makes
    lock = _locked(run_dir)
    try:
        pointer = _check_run_dir(config, run_dir, resume, force)
        return _train(config, run_dir, pointer, problem, progress)
    except OSError as error:  # SB3's and the logs' writes name no file: the run's folder
        raise named(error, run_dir) from error
    finally:
        lock.release()
        if made is not None and not _contents(run_dir):  # refused: nothing left behind
            _remove_empty(run_dir, made)


def _train(config: TrainConfig, run_dir: Path, pointer: dict | None, problem, progress) -> dict:
    if config.torch_threads:
        torch.set_num_threads(config.torch_threads)
    run = RunState(config, run_dir)
    if pointer is None:
        model = _new_model(config, problem)  # a model that cannot be built touches no file
        _start_run_dir(config, run_dir)
        _write_headers(config, run_dir)
    else:
        model, state = restore(
            run_dir, pointer, config, problem, lambda envs: _new_model(config, problem, envs)
        )
        run.update, run.elapsed = state["update"], state["elapsed"]
        run.rows, run.best, run.guard = list(state["rows"]), state["best"], state["guard"]
        truncate_log(run_dir / "log.csv", run.update)
        if config.eval_interval:
            # the checkpoint was written before its update's check: that one runs again
            truncate_log(run_dir / "eval.csv", (run.update - 1) // config.eval_interval)
    problem.write(run_dir)  # problem.json (and a pool's tasks.json)
    try:
        checks = _learn(config, model, run, run_dir, progress, problem)
    finally:
        model.get_env().close()  # the worker processes end with the run
    if checks is not None:
        checks.run_check()  # the final policy is a candidate too (once per update)
    policy = _deliver(config, model, run, run_dir, problem)
    summary = {
        "run": config.run_name,
        "frames": model.num_timesteps,
        "updates": run.update,
        "frames_to_solve": frames_to_solve(run.rows),
        "final_success_rate": next(
            (r["success_rate"] for r in reversed(run.rows) if r["success_rate"] is not None),
            None,
        ),
        "seconds": round(run.elapsed, 1),
        "stopped_early": run.stop,
    }
    if config.solved_guard:
        summary["undone_updates"] = run.guard.undone
        summary["guard_released"] = run.guard.released
    if config.keep_best:
        summary["kept"] = "last update" if policy is model else "best check"

    def final(title: str) -> str | None:  # a bar per evaluation after training's
        return f"evaluation of {title}" if progress else None

    if config.eval_episodes:
        summary["evaluation"] = evaluate(
            config, policy, config.eval_episodes, problem, progress=final("model.zip")
        )
    if run.best is not None:
        summary["best"] = run.best
    if run.best is not None and config.eval_episodes:  # the policy model.zip is not
        if not config.keep_best:
            best = _load(config, problem, run_dir / "best_model.zip")
            summary["evaluation_best"] = evaluate(
                config, best, config.eval_episodes, problem, progress=final("best_model.zip")
            )
        elif policy is model:
            summary["evaluation_last"] = summary["evaluation"]
        else:
            summary["evaluation_last"] = evaluate(
                config, model, config.eval_episodes, problem, progress=final("last_model.zip")
            )
    write_json(run_dir / "summary.json", summary)
    return summary


def _deliver(config: TrainConfig, model, run: RunState, run_dir: Path, problem):
    """Write the run's policy, model.zip, and return it: the last update's, or with
    keep_best the best greedy check's if some start of it succeeded (a check in which none
    did tells no policy from another; the last update's is then kept), the last update's
    being last_model.zip."""
    if config.keep_best:
        save_policy(model, run_dir / "last_model.zip")
    if not (config.keep_best and run.best is not None and run.best["success_rate"] > 0):
        save_policy(model, run_dir / "model.zip")
        return model
    write_atomically(
        run_dir / "model.zip", lambda path: shutil.copyfile(run_dir / "best_model.zip", path)
    )
    return _load(config, problem, run_dir / "model.zip")


def _learn(config: TrainConfig, model, run: RunState, run_dir: Path, progress: bool, problem):
    model.set_logger(configure(str(run_dir / "tensorboard"), ["tensorboard"]))
    check = GreedyCheck(config, problem) if config.eval_interval else None
    callbacks, checks = callbacks_for(run, progress, check)
    remaining = config.frames - model.num_timesteps
    if remaining > 0 and not (
        config.stop_when_solved
        and not config.stop_when_optimal  # that stop is decided at a check, rerun on resume
        and solved_for(run.rows) >= config.stop_when_solved
    ):
        model.learn(
            total_timesteps=remaining, callback=callbacks, reset_num_timesteps=False, log_interval=1
        )
    return checks


def load_model(run_dir: str | Path):
    """A finished run's config and policy (model.zip), the model built from its config.json
    and problem.json and the zip's tensors loaded into it (nothing unpickled)."""
    from taskdecomp.problem import problem_of_run

    run_dir = Path(run_dir)
    config = read_run_config(run_dir)
    return config, _load(config, problem_of_run(run_dir, config), run_dir / "model.zip")
