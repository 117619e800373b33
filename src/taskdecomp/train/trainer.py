"""Training a policy on a reward env: PPO + LSTM (sb3-contrib's RecurrentPPO) at Table A2, or
plain PPO on the observation with the sub-task index.

Holds:
    train -- one run in its own folder: config.json, log.csv (a row per update), TensorBoard
        events, checkpoints every ``save_interval`` updates, the final model and summary.json;
        with ``eval_interval``, eval.csv (a greedy check every that many updates) and
        best_model.zip. ``resume=True`` continues a killed run from its last checkpoint.
    evaluate -- greedy and sampled rollouts of a trained model beside verify's optimum.
    GreedyCheck -- the greedy episode from each start direction, the check of eval.csv.
    RunError -- a run folder that exists, or has nothing to resume.

A checkpoint holds the policy and optimizer (SB3's zip), the envs mid-episode (they pickle),
the last observations and LSTM states, and the torch, numpy and Python random states, so a
resumed run continues exactly where the checkpoint was: same seed, same log.
"""

from __future__ import annotations

import csv
import json
import pickle
import random
import shutil
import time
from pathlib import Path

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import configure

from taskdecomp.errors import TaskdecompError
from taskdecomp.files import write_atomically, write_json
from taskdecomp.train.config import OPTIMAL_MEASURES, TrainConfig
from taskdecomp.train.envs import make_env, make_vec_env
from taskdecomp.train.metrics import LOG_COLUMNS, frames_to_solve, solved_for, update_row

__all__ = ["EVAL_COLUMNS", "GreedyCheck", "RunError", "evaluate", "load_model", "train"]

EVAL_COLUMNS = (
    "update",
    "frames",
    "success_rate",
    "length_over_optimum",
    "longest_over_optimum",
    "best",
)


class RunError(TaskdecompError):
    """A run folder in the way, or a resume with nothing to resume."""


def _algorithm(config: TrainConfig):
    if config.algorithm == "ppo":
        return PPO
    from sb3_contrib import RecurrentPPO

    return RecurrentPPO


def _subtasks(config: TrainConfig):
    """The run's sub-tasks, refused (with verify's reason) when no policy could complete
    them: the planner fails on an impossible task, the product search on sub-tasks that
    block every MiniGrid solution."""
    from taskdecomp.reward import cached_subtasks
    from taskdecomp.verify import SceneDFA, Solution, solve

    scene, task = config.scene_and_task()
    subtasks = cached_subtasks(scene, (task,))
    dfa = SceneDFA(scene, task)
    for start in dfa.start_states():
        result = solve(dfa, start, subtasks if config.shield_on else None)
        if not isinstance(result, Solution):
            raise RunError(f"{config.run_name}: verify finds no solution: {result.reason}")
    return subtasks


class RunLogger(BaseCallback):
    """Per update: a log.csv row, TensorBoard scalars, the progress bar, checkpoints, early
    stop."""

    def __init__(
        self,
        config: TrainConfig,
        run_dir: Path,
        update: int,
        progress: bool,
        elapsed: float,
        check: GreedyCheck | None = None,
        best: dict | None = None,
    ):
        super().__init__()
        self.check, self.best = check, best
        self.checked_update: int | None = None
        self.config, self.run_dir = config, run_dir
        self.update, self.saved_update = update, update
        self.elapsed = elapsed
        self.episodes: list[dict] = []
        self.rows: list[dict] = []
        self.stop = False
        self.progress = progress
        self.bar = None

    def _on_training_start(self) -> None:
        self.last_time = time.perf_counter()
        self.last_frames = self.num_timesteps
        if self.progress:
            from tqdm import tqdm

            self.bar = tqdm(
                total=self.config.frames,
                initial=self.num_timesteps,
                unit="frames",
                desc=self.config.run_name,
            )

    def _on_rollout_start(self) -> None:
        # after the previous update's optimisation: what a resumed run must start from
        if (
            self.update
            and self.update % self.config.save_interval == 0
            and self.update != self.saved_update
        ):
            save_checkpoint(self.model, self, self.run_dir)
            self.saved_update = self.update
        if self.check and self.update and self.update % self.config.eval_interval == 0:
            self.greedy_check()

    def greedy_check(self) -> None:
        """Check the policy of ``self.update`` (once); a better one than the best so far
        (more successes, then shorter episodes) becomes best_model.zip."""
        if self.update == self.checked_update:
            return
        self.checked_update = self.update
        result = self.check(self.model)
        better = self.best is None or GreedyCheck.score(result) > GreedyCheck.score(self.best)
        row = {"update": self.update, "frames": self.num_timesteps, **result, "best": int(better)}
        if better:
            write_atomically(self.run_dir / "best_model.zip", self.model.save)
            self.best = row
        with open(self.run_dir / "eval.csv", "a", newline="") as handle:
            csv.DictWriter(handle, EVAL_COLUMNS).writerow(row)
        for key in ("success_rate", "length_over_optimum"):
            if result[key] is not None:
                self.logger.record(f"greedy/{key}", result[key])
        factor, held = self.config.stop_when_optimal, self.config.stop_when_solved
        if (
            factor
            and GreedyCheck.near_optimal(result, factor, self.config.optimal_measure)
            and (not held or solved_for(self.rows) >= held)
        ):
            self.stop = True  # the final model is this checked policy

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            if "episode" in info:
                self.episodes.append(info["episode"])
        return not self.stop

    def _on_rollout_end(self) -> None:
        now = time.perf_counter()
        self.update += 1
        seconds = now - self.last_time
        self.elapsed += seconds
        fps = (self.num_timesteps - self.last_frames) / max(seconds, 1e-9)
        self.last_time, self.last_frames = now, self.num_timesteps
        row = update_row(self.update, self.num_timesteps, fps, self.elapsed, self.episodes)
        self.episodes = []
        self.rows.append(row)
        with open(self.run_dir / "log.csv", "a", newline="") as handle:
            csv.DictWriter(handle, LOG_COLUMNS).writerow(row)
        for key in ("fps", "return_mean", "length_mean", "success_rate", "subtasks_mean"):
            if row[key] is not None:
                self.logger.record(f"taskdecomp/{key}", row[key])
        if self.bar is not None:
            self.bar.update(self.num_timesteps - self.bar.n)
            self.bar.set_postfix(
                fps=f"{fps:.0f}", ret=row["return_mean"], success=row["success_rate"]
            )
        held = self.config.stop_when_solved
        if held and solved_for(self.rows) >= held:
            if not self.config.stop_when_optimal:
                self.stop = True
            elif self.config.solved_learning_rate is not None:
                # from this update's optimisation on, for good: the model saves the rate,
                # so a resumed run keeps it
                self.model.learning_rate = self.config.solved_learning_rate
                self.model._setup_lr_schedule()

    def _on_training_end(self) -> None:
        if self.bar is not None:
            self.bar.close()


def save_checkpoint(model, logger: RunLogger, run_dir: Path) -> None:
    """Write the checkpoint of ``logger.update`` and point checkpoint.json at it; the
    previous one is removed only once the new one is whole."""
    folder = run_dir / "checkpoints"
    folder.mkdir(exist_ok=True)
    stem = f"update{logger.update:05d}"
    write_atomically(folder / f"{stem}.zip", model.save)
    state = {
        "update": logger.update,
        "elapsed": logger.elapsed,
        "envs": model.get_env().unwrapped.envs if hasattr(model.get_env(), "unwrapped") else None,
        "last_obs": model._last_obs,
        "last_episode_starts": model._last_episode_starts,
        "last_lstm_states": getattr(model, "_last_lstm_states", None),
        "ep_info_buffer": model.ep_info_buffer,
        "ep_success_buffer": model.ep_success_buffer,
        "n_updates": model._n_updates,
        "rng": (torch.get_rng_state(), np.random.get_state(), random.getstate()),
        "rows": logger.rows,
        "best": logger.best,
    }
    write_atomically(folder / f"{stem}.pkl", lambda tmp: tmp.write_bytes(pickle.dumps(state)))
    previous = _checkpoint(run_dir)
    write_json(
        run_dir / "checkpoint.json",
        {"update": logger.update, "frames": model.num_timesteps, "stem": stem},
    )
    if previous and previous["stem"] != stem:
        for suffix in (".zip", ".pkl"):
            (folder / f"{previous['stem']}{suffix}").unlink(missing_ok=True)


def _checkpoint(run_dir: Path) -> dict | None:
    path = run_dir / "checkpoint.json"
    return json.loads(path.read_text()) if path.is_file() else None


def _base_envs(vec_env):
    """The gym envs inside a DummyVecEnv, through SB3's own vec wrappers."""
    while hasattr(vec_env, "venv"):
        vec_env = vec_env.venv
    return vec_env.envs


def _prepare_run_dir(config: TrainConfig, run_dir: Path, resume: bool, force: bool) -> dict | None:
    if resume:
        stored = run_dir / "config.json"
        if not stored.is_file():
            raise RunError(
                f"{run_dir}: nothing to resume (no config.json); start it without --resume"
            )
        if TrainConfig.from_dict(json.loads(stored.read_text()), str(stored)) != config:
            raise RunError(
                f"{run_dir}: its config.json differs from this run's settings; "
                "resume with the same ones"
            )
        if (run_dir / "summary.json").is_file():
            raise RunError(f"{run_dir}: the run is finished; nothing to resume")
        return _checkpoint(run_dir)
    if run_dir.exists() and any(run_dir.iterdir()):
        if not force:
            raise RunError(
                f"{run_dir} exists; pass --resume to continue it or --force to start it again"
            )
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    write_json(run_dir / "config.json", config.to_dict())
    return None


def train(
    config: TrainConfig,
    run_dir: str | Path,
    resume: bool = False,
    force: bool = False,
    progress: bool = True,
) -> dict:
    """Train one run and return its summary (frames to solve, final success, evaluation)."""
    config.check()
    run_dir = Path(run_dir)
    subtasks = _subtasks(config)  # a task the planner refuses fails here, before any file
    checkpoint = _prepare_run_dir(config, run_dir, resume, force)
    if config.torch_threads:
        torch.set_num_threads(config.torch_threads)
    algorithm = _algorithm(config)
    update, elapsed = 0, 0.0
    if checkpoint is None:
        try:
            model = algorithm(
                "MultiInputLstmPolicy"
                if config.algorithm == "recurrent-ppo"
                else "MultiInputPolicy",
                make_vec_env(config, subtasks),
                **_hyperparameters(config),
            )
        except BaseException:
            if not resume:  # the folder is this call's: leave nothing half-made behind
                shutil.rmtree(run_dir, ignore_errors=True)
            raise
        with open(run_dir / "log.csv", "w", newline="") as handle:
            csv.DictWriter(handle, LOG_COLUMNS).writeheader()
        if config.eval_interval:
            with open(run_dir / "eval.csv", "w", newline="") as handle:
                csv.DictWriter(handle, EVAL_COLUMNS).writeheader()
        rows: list[dict] = []
        best = None
    else:
        model, state = _restore(config, run_dir, checkpoint, algorithm)
        update, elapsed, rows = state["update"], state["elapsed"], state["rows"]
        best = state.get("best")
        _truncate_log(run_dir / "log.csv", update)
        if config.eval_interval:
            # the checkpoint was written before its update's check: that one runs again
            _truncate_log(run_dir / "eval.csv", (update - 1) // config.eval_interval)
    model.set_logger(configure(str(run_dir / "tensorboard"), ["tensorboard"]))
    check = GreedyCheck(config, subtasks) if config.eval_interval else None
    logger = RunLogger(config, run_dir, update, progress, elapsed, check, best)
    logger.rows = list(rows)
    remaining = config.frames - model.num_timesteps
    if remaining > 0 and not (
        config.stop_when_solved
        and not config.stop_when_optimal  # that stop is decided at a check, rerun on resume
        and solved_for(rows) >= config.stop_when_solved
    ):
        model.learn(
            total_timesteps=remaining, callback=logger, reset_num_timesteps=False, log_interval=1
        )
    if check:
        logger.greedy_check()  # the final policy is a candidate too (once per update)
    model.save(run_dir / "model.zip")
    summary = {
        "run": config.run_name,
        "frames": model.num_timesteps,
        "updates": logger.update,
        "frames_to_solve": frames_to_solve(logger.rows),
        "final_success_rate": next(
            (r["success_rate"] for r in reversed(logger.rows) if r["success_rate"] is not None),
            None,
        ),
        "seconds": round(logger.elapsed, 1),
        "stopped_early": logger.stop,
    }
    if config.eval_episodes:
        summary["evaluation"] = evaluate(config, model, config.eval_episodes, subtasks)
    if logger.best is not None:
        summary["best"] = logger.best
        if config.eval_episodes:
            best_model = algorithm.load(run_dir / "best_model.zip", device="cpu")
            summary["evaluation_best"] = evaluate(
                config, best_model, config.eval_episodes, subtasks
            )
    write_json(run_dir / "summary.json", summary)
    return summary


def _hyperparameters(config: TrainConfig) -> dict:
    from stable_baselines3.common.utils import LinearSchedule

    from taskdecomp.train.network import policy_kwargs

    return {
        # SB3's progress runs over config.frames across resumes (reset_num_timesteps=False)
        "learning_rate": LinearSchedule(config.learning_rate, 0.0, 1.0)
        if config.anneal_lr
        else config.learning_rate,
        "n_steps": config.frames_per_proc,
        "batch_size": config.batch_size,
        "n_epochs": config.epochs,
        "gamma": config.discount,
        "gae_lambda": config.gae_lambda,
        "clip_range": config.clip_eps,
        "target_kl": config.target_kl,
        "ent_coef": config.entropy_coef,
        "vf_coef": config.value_loss_coef,
        "max_grad_norm": config.max_grad_norm,
        "policy_kwargs": policy_kwargs(
            config.memory_size, config.adam_eps, recurrent=config.algorithm == "recurrent-ppo"
        ),
        "seed": config.seed,
        "device": "cpu",
    }


def _restore(config: TrainConfig, run_dir: Path, checkpoint: dict, algorithm):
    from stable_baselines3.common.vec_env import DummyVecEnv

    folder = run_dir / "checkpoints"
    with open(folder / f"{checkpoint['stem']}.pkl", "rb") as handle:
        state = pickle.load(handle)
    envs = state["envs"]
    vec_env = DummyVecEnv([lambda env=env: env for env in envs])
    model = algorithm.load(folder / f"{checkpoint['stem']}.zip", env=vec_env, device="cpu")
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


def _truncate_log(path: Path, updates: int) -> None:
    """Keep the header and the first ``updates`` rows: a resumed run writes the rest again."""
    lines = path.read_text().splitlines(keepends=True)
    write_atomically(path, lambda tmp: tmp.write_text("".join(lines[: updates + 1])))


def load_model(run_dir: str | Path):
    run_dir = Path(run_dir)
    config = TrainConfig.from_dict(json.loads((run_dir / "config.json").read_text()))
    return config, _algorithm(config).load(run_dir / "model.zip", device="cpu")


def _optimum(config: TrainConfig, env) -> dict[int, int | None]:
    """Verify's optimum per start direction (with the sub-tasks when the shield is on, of the
    goal alone when it is off)."""
    from taskdecomp.verify import SceneDFA, Solution, solve

    scene_env = env.unwrapped
    dfa = SceneDFA(scene_env.scene, scene_env.task)
    constrained = env.get_wrapper_attr("subtasks") if config.shield_on else None
    optimum = {}
    for start in dfa.start_states():
        solution = solve(dfa, start, constrained)
        optimum[start.direction] = solution.length if isinstance(solution, Solution) else None
    return optimum


def _episode(model, env, seed: int, greedy: bool, recurrent: bool, limit: int | None = None):
    """One episode from ``env.reset(seed=seed)``: (success, steps, start direction); one cut
    at ``limit`` steps is not a success."""
    obs, _ = env.reset(seed=seed)
    direction = int(env.unwrapped.agent_dir)
    state, start, done, steps, info = None, np.ones((1,), dtype=bool), False, 0, {}
    while not done:
        if recurrent:
            action, state = model.predict(
                obs, state=state, episode_start=start, deterministic=greedy
            )
        else:
            action, _ = model.predict(obs, deterministic=greedy)
        obs, _, terminated, truncated, info = env.step(int(action))
        start = np.zeros((1,), dtype=bool)
        steps += 1
        done = terminated or truncated or (limit is not None and steps >= limit)
    return bool(info.get("success")), steps, direction


class GreedyCheck:
    """The greedy (argmax) episode from each start direction of the task, the first seeds
    from 10,000 that draw it: the whole start distribution, since the scene is fixed. An
    episode past twice verify's optimum counts as failed (a greedy policy that long is
    looping), so a check costs at most twice the optimum's steps per direction."""

    def __init__(self, config: TrainConfig, subtasks=None, first_seed: int = 10_000) -> None:
        self.env = make_env(config, subtasks)()
        self.optimum = _optimum(config, self.env)
        self.recurrent = config.algorithm == "recurrent-ppo"
        self.seeds: dict[int, int] = {}
        for seed in range(first_seed, first_seed + 1000):
            self.env.reset(seed=seed)
            self.seeds.setdefault(int(self.env.unwrapped.agent_dir), seed)
            if set(self.seeds) >= set(self.optimum):
                break

    def __call__(self, model) -> dict:
        successes, ratios = 0, []
        for direction, optimum in sorted(self.optimum.items()):
            limit = 2 * optimum if optimum else None
            success, steps, _ = _episode(
                model, self.env, self.seeds[direction], True, self.recurrent, limit
            )
            if success:
                successes += 1
                if optimum:
                    ratios.append(steps / optimum)
        return {
            "success_rate": round(successes / len(self.optimum), 4),
            "length_over_optimum": round(float(np.mean(ratios)), 4) if ratios else None,
            "longest_over_optimum": round(max(ratios), 4) if ratios else None,
        }

    @staticmethod
    def near_optimal(result: dict, factor: float, measure: str = "longest") -> bool:
        """Every start succeeded, each within ``factor`` of its optimum (``measure``
        'longest'), or their mean within it ('mean')."""
        ratio = result[OPTIMAL_MEASURES[measure]]
        return result["success_rate"] == 1.0 and ratio is not None and ratio <= factor

    @staticmethod
    def score(result: dict) -> tuple:
        ratio = result["length_over_optimum"]
        return (result["success_rate"], -ratio if ratio is not None else -np.inf)


def evaluate(config: TrainConfig, model, episodes: int, subtasks=None, seed: int = 10_000) -> dict:
    """Rollouts of the trained policy, greedy (argmax) and sampled (as rl-starter-files'
    evaluate does): success rate and mean length, beside verify's optimum for the same start
    directions (with the sub-tasks when the shield is on, of the goal alone when it is off)."""
    env = make_env(config, subtasks)()
    optimum = _optimum(config, env)
    result = {"episodes": episodes, "optimum_by_direction": {str(k): v for k, v in optimum.items()}}
    for mode in ("greedy", "sampled"):
        result[mode] = _rollouts(config, model, env, optimum, episodes, seed, mode == "greedy")
    env.close()
    return result


def _rollouts(config, model, env, optimum, episodes: int, seed: int, greedy: bool) -> dict:
    recurrent = config.algorithm == "recurrent-ppo"
    successes, lengths, ratios = 0, [], []
    torch.manual_seed(seed)  # sampled actions: the same every evaluation
    for episode in range(episodes):
        success, steps, direction = _episode(model, env, seed + episode, greedy, recurrent)
        if success:
            successes += 1
            lengths.append(steps)
            if optimum.get(direction):
                ratios.append(steps / optimum[direction])
    return {
        "success_rate": successes / episodes,
        "mean_length": float(np.mean(lengths)) if lengths else None,
        "length_over_optimum": float(np.mean(ratios)) if ratios else None,
    }
