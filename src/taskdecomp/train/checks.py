"""The checks of a run's settings together: what no run can use, said with the fix.

Holds:
    MAX_UPDATE_FRAMES -- the most frames one update may gather.
    check_config -- ConfigError for a setting out of range, or settings that cannot go
        together (each message names the flag).
    check_update_frames -- ConfigError for an update too large to allocate, or frames that are
        not a whole number of updates.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from taskdecomp.reward_names import REWARDS
from taskdecomp.train.backends import BACKENDS
from taskdecomp.train.settings import ConfigError, check_value, flag_of

if TYPE_CHECKING:
    from taskdecomp.train.config import TrainConfig

__all__ = ["MAX_UPDATE_FRAMES", "check_config", "check_update_frames"]

ALGORITHMS = tuple(BACKENDS)
#: what stop_when_optimal bounds -> the greedy check's column (eval.csv) holding it
OPTIMAL_MEASURES = {"longest": "longest_over_optimum", "mean": "length_over_optimum"}
#: the most frames one update may gather (its buffers are allocated at once)
MAX_UPDATE_FRAMES = 2**18


def check_config(config: TrainConfig) -> None:
    from taskdecomp.reward.errors import RewardError

    for setting in config.settings():
        value = getattr(config, setting.name)
        if setting.check is None:
            check_value(setting.name, setting.kind, value, setting.rule)
            continue
        try:  # a reward add-on's own check, the one make_reward_env makes
            setting.check(setting.name, value)
        except RewardError as error:  # 'navigation must be ...': the flag after the name
            rest = str(error).removeprefix(setting.name)
            raise ConfigError(f"{setting.name} ({flag_of(setting.name)}){rest}") from None
    if config.seed + config.n_envs - 1 > 2**32 - 1:
        raise ConfigError(
            f"seed (--seed) {config.seed} + n_envs {config.n_envs} - 1 passes 2**32 - 1, "
            "the largest seed NumPy takes; choose a smaller seed"
        )
    if config.reward not in REWARDS:
        raise ConfigError(f"unknown reward '{config.reward}'; choose one of: {', '.join(REWARDS)}")
    if config.spec is not None:
        from taskdecomp.ltl import SpecError, parse_formula

        try:
            parse_formula(config.spec)
        except SpecError as error:
            raise ConfigError(f"spec (--spec): {error}") from None
    if config.spec is not None and config.task is not None:
        raise ConfigError("give the task in words (--task) or as a spec (--spec), not both")
    if config.spec is not None and config.planner != "optimal":
        raise ConfigError(
            "a task with time (--spec) is planned by the optimal planner; leave out --planner"
        )
    if config.planner not in ("optimal", "q-learning"):
        raise ConfigError(f"unknown planner '{config.planner}'; choose one of: optimal, q-learning")
    if config.algorithm not in ALGORITHMS:
        raise ConfigError(
            f"unknown algorithm '{config.algorithm}'; choose one of: {', '.join(ALGORITHMS)}"
        )
    for name in ("rollout_workers", "update_threads"):
        value = getattr(config, name)
        if value > (name == "rollout_workers") and config.algorithm != "recurrent-ppo":
            raise ConfigError(
                f"{name} {value} is for recurrent-ppo; leave it out for {config.algorithm}"
            )
    if config.frames_per_update < 2:
        raise ConfigError(
            f"an update of n_envs x n_steps = {config.frames_per_update} frame is "
            "too few for PPO; use at least 2"
        )
    check_update_frames(config)
    if config.frames_per_update % config.batch_size:
        raise ConfigError(
            f"batch_size {config.batch_size} must divide the {config.frames_per_update} "
            "frames of an update"
        )
    if config.algorithm == "recurrent-ppo" and (
        config.n_steps % config.recurrence or config.batch_size % config.recurrence
    ):
        raise ConfigError(
            f"recurrence {config.recurrence} must divide n_steps "
            f"({config.n_steps}) and batch_size ({config.batch_size}): "
            "recurrent-ppo trains on chunks of that many steps"
        )
    from taskdecomp.train.guard import check_after_solve

    check_after_solve(config)
    from taskdecomp.reward.addons import check_needs

    try:  # the values by the fields' ranges above; here what goes together
        check_needs(config.addon_values())
    except RewardError as error:
        raise ConfigError(str(error)) from error
    if config.keep_best and not config.eval_interval:
        raise ConfigError("keep_best needs an eval_interval: the greedy checks it keeps from")
    if config.stop_when_optimal and (config.stop_when_optimal < 1 or not config.eval_interval):
        raise ConfigError(
            f"stop_when_optimal {config.stop_when_optimal} needs a factor of 1 or more and "
            "an eval_interval to check it at (or 0 to stop otherwise)"
        )
    if config.optimal_measure not in OPTIMAL_MEASURES:
        raise ConfigError(
            f"unknown optimal_measure '{config.optimal_measure}'; choose one of: "
            f"{', '.join(OPTIMAL_MEASURES)}"
        )


def check_update_frames(config: TrainConfig) -> None:
    """An update's frames fit in memory, and the frames are a whole number of updates (PPO
    trains whole updates: 2,048 frames at 32 x 128 a update would train 4,096)."""
    per, size = config.frames_per_update, f"n_envs {config.n_envs} x n_steps "
    size += f"{config.n_steps} = {config.frames_per_update:,} frames"
    if per > MAX_UPDATE_FRAMES:
        raise ConfigError(
            f"an update of {size} is more than the {MAX_UPDATE_FRAMES:,} one update "
            "may gather; lower --n-envs or --n-steps"
        )
    if config.frames % per:
        low, high = config.frames // per * per, (config.frames // per + 1) * per
        raise ConfigError(
            f"frames (--frames) {config.frames:,} is not a whole number of updates "
            f"of {size}: PPO trains whole updates, so it would train {high:,}; give "
            + (f"--frames {low} or {high}" if low else f"--frames {high}")
        )
