"""The trainer's jobs during ``learn``, one SB3 callback each, sharing one RunState (the
log rows, the best check, the guard's state); each takes its own settings, and only
``callbacks_for`` reads the run's config.

Holds:
    RunState -- what the callbacks share: the update count, the log rows, the best greedy
        check, elapsed seconds, whether to stop.
    UpdateLog -- per update (a rollout and its optimisation): a log.csv row and TensorBoard
        scalars; ends ``learn`` once any job asks to stop.
    ProgressBar -- tqdm, with frames per second, return and success.
    Checkpoints -- a checkpoint every ``save_interval`` updates.
    GreedyChecks -- a greedy check every ``eval_interval`` updates (eval.csv, best_model.zip),
        and the stop at a near-optimal policy.
    SolvedHold -- the stop once success has held, or the learning-rate switch there.
    SolvedGuard -- once success has held, an update whose next rollout does worse undone
        (:mod:`taskdecomp.train.guard`).
    callbacks_for -- the list a run's config asks for, in the order they must run.

SB3's own CheckpointCallback, EvalCallback and StopTrainingOn* act per step or per episode
reward; these act per update, on the success rate and on verify's optimum.
"""

from __future__ import annotations

import csv
import time
from dataclasses import dataclass, field
from pathlib import Path

from stable_baselines3.common.callbacks import BaseCallback, CallbackList

from taskdecomp.train.checkpoint import (
    clear_memory,
    save_checkpoint,
    save_policy,
    set_learning_rate,
)
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.evaluation import GreedyCheck
from taskdecomp.train.guard import Guard, GuardRule, Holds, judge
from taskdecomp.train.metrics import LOG_COLUMNS, solved_for, update_row

__all__ = ["EVAL_COLUMNS", "RunState", "callbacks_for"]

EVAL_COLUMNS = (
    "update",
    "frames",
    "success_rate",
    "length_over_optimum",
    "longest_over_optimum",
    "best",
)


@dataclass
class RunState:
    config: TrainConfig
    run_dir: Path
    update: int = 0
    elapsed: float = 0.0
    rows: list[dict] = field(default_factory=list)
    best: dict | None = None
    stop: bool = False
    guard: Guard = field(default_factory=Guard)


class _Job(BaseCallback):
    def __init__(self, run: RunState) -> None:
        super().__init__()
        self.run = run

    def _on_step(self) -> bool:
        return True


class UpdateLog(_Job):
    def __init__(self, run: RunState) -> None:
        super().__init__(run)
        self.episodes: list[dict] = []

    def _on_training_start(self) -> None:
        self.last_time = time.perf_counter()
        self.last_frames = self.num_timesteps

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            # an episode started along the plan (PlanStarts) is training, not a measurement
            if "episode" in info and not info["episode"].get("plan_start"):
                self.episodes.append(info["episode"])
        return not self.run.stop

    def _on_rollout_end(self) -> None:
        run = self.run
        now = time.perf_counter()
        run.update += 1
        seconds = now - self.last_time
        run.elapsed += seconds
        self.fps = (self.num_timesteps - self.last_frames) / max(seconds, 1e-9)
        self.last_time, self.last_frames = now, self.num_timesteps
        row = update_row(run.update, self.num_timesteps, self.fps, run.elapsed, self.episodes)
        self.episodes = []
        run.rows.append(row)
        with open(run.run_dir / "log.csv", "a", newline="") as handle:
            csv.DictWriter(handle, LOG_COLUMNS).writerow(row)
        for key in ("fps", "return_mean", "length_mean", "success_rate", "subtasks_mean"):
            if row[key] is not None:
                self.logger.record(f"taskdecomp/{key}", row[key])


class ProgressBar(_Job):
    def __init__(self, run: RunState, frames: int, label: str) -> None:
        super().__init__(run)
        self.frames, self.label = frames, label

    def _on_training_start(self) -> None:
        from tqdm import tqdm

        self.bar = tqdm(total=self.frames, initial=self.num_timesteps, unit="frames",
                        desc=self.label)  # fmt: skip

    def _on_rollout_end(self) -> None:
        row = self.run.rows[-1]
        self.bar.update(self.num_timesteps - self.bar.n)
        self.bar.set_postfix(
            fps=f"{row['fps']:.0f}", ret=row["return_mean"], success=row["success_rate"]
        )

    def _on_training_end(self) -> None:
        self.bar.close()


class Checkpoints(_Job):
    """A checkpoint every ``every`` updates."""

    def __init__(self, run: RunState, every: int) -> None:
        super().__init__(run)
        self.every, self.saved_update = every, run.update

    def _on_rollout_start(self) -> None:
        # after the previous update's optimisation: what a resumed run must start from
        update = self.run.update
        if update and update % self.every == 0 and update != self.saved_update:
            save_checkpoint(self.model, self.run, self.run.run_dir)
            self.saved_update = update


class GreedyChecks(_Job):
    """A greedy check every ``every`` updates, the best kept as best_model.zip; with a
    ``stop`` factor, the run stops at a check within it of verify's optimum (by ``measure``)
    once success has held ``hold`` updates (0: at once)."""

    def __init__(self, run: RunState, check: GreedyCheck, every: int, stop: float = 0.0,
                 measure: str = "longest", hold: int = 0) -> None:  # fmt: skip
        super().__init__(run)
        self.check, self.every = check, every
        self.stop, self.measure, self.hold = stop, measure, hold
        self.checked_update: int | None = None

    def _on_rollout_start(self) -> None:
        if self.run.update and self.run.update % self.every == 0:
            self.run_check()

    def run_check(self) -> None:
        """Check the policy of the current update (once); a better one than the best so far
        (more successes, then shorter episodes) becomes best_model.zip."""
        run = self.run
        if run.update == self.checked_update:
            return
        self.checked_update = run.update
        result = self.check(self.model)
        better = run.best is None or GreedyCheck.score(result) > GreedyCheck.score(run.best)
        row = {"update": run.update, "frames": self.num_timesteps, **result, "best": int(better)}
        if better:
            save_policy(self.model, run.run_dir / "best_model.zip")
            run.best = row
        with open(run.run_dir / "eval.csv", "a", newline="") as handle:
            csv.DictWriter(handle, EVAL_COLUMNS).writerow(row)
        for key in ("success_rate", "length_over_optimum", "longest_over_optimum"):
            if result[key] is not None:
                self.logger.record(f"greedy/{key}", result[key])
        self.logger.dump(self.num_timesteps)  # at the check's frames, as eval.csv has them
        if (
            self.stop
            and GreedyCheck.near_optimal(result, self.stop, self.measure)
            and (not self.hold or solved_for(run.rows) >= self.hold)
        ):
            run.stop = True  # the final model is this checked policy


class SolvedHold(_Job):
    """Once success has held: the stop after ``stop`` updates (0: none), and the learning
    rate ``rate`` from ``rate_hold`` updates on (None: the rate throughout)."""

    def __init__(self, run: RunState, stop: int, rate: float | None, rate_hold: int) -> None:
        super().__init__(run)
        self.stop, self.rate, self.rate_hold = stop, rate, rate_hold

    def _on_rollout_end(self) -> None:
        solved = solved_for(self.run.rows)
        if self.stop and solved >= self.stop:
            self.run.stop = True
        if self.rate is not None and self.rate_hold and solved >= self.rate_hold:
            set_learning_rate(self.model, self.rate)


class SolvedGuard(_Job):
    """The solved guard (:mod:`taskdecomp.train.guard`) by its own settings: ``rule``, and
    ``forget`` to clear the memory the policy undone wrote; it reads the run's log rows."""

    def __init__(self, run: RunState, rule: GuardRule, forget: bool) -> None:
        super().__init__(run)
        self.rule, self.forget = rule, forget

    def _on_rollout_end(self) -> None:
        run = self.run
        # after SolvedHold: the good policy kept is the one with the rate it trains at
        train = judge(run.guard, run.rows, self.rule, self.model.policy)
        self.model.skip_update = not train  # type: ignore[attr-defined]  # TruncatedRecurrentPPO
        if not train and self.forget:
            # the memory of the episodes in progress is the undone policy's: looping episodes
            # the policy put back would otherwise go on with it
            clear_memory(self.model)
        self.logger.record("taskdecomp/undone_updates", len(run.guard.undone))


def callbacks_for(
    run: RunState, progress: bool, check: GreedyCheck | None
) -> tuple[CallbackList, GreedyChecks | None]:
    """The jobs of a run in the order they run: at an update's end the row is logged before
    the stops read it; at the next update's start the checkpoint is written before the check
    (a resumed run checks that update again)."""
    config, holds = run.config, Holds.of(run.config)
    jobs: list[BaseCallback] = [UpdateLog(run)]
    if progress:
        jobs.append(ProgressBar(run, config.frames, config.label))
    jobs.append(Checkpoints(run, config.save_interval))
    checks = None
    if check is not None:
        checks = GreedyChecks(run, check, config.eval_interval, config.stop_when_optimal,
                              config.optimal_measure, holds.check)  # fmt: skip
        jobs.append(checks)
    jobs.append(SolvedHold(run, holds.stop, config.solved_learning_rate, holds.after))
    if run.config.solved_guard:
        jobs.append(SolvedGuard(run, GuardRule.of(run.config), run.config.guard_forget))
    return CallbackList(jobs), checks
