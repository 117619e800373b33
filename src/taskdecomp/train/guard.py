"""The solved guard: once a run is solved, an update whose policy then does worse is undone.

Holds:
    Guard -- the guard's state (the episode lengths of the last rollouts that passed, the
        last policy that passed with its optimizer, the updates undone), kept in the run's
        checkpoints.
    guard_hold -- the updates success must hold 0.9 before the guard takes over.
    judge -- after a rollout: arm the guard, keep the policy that passed, or put the last one
        that passed back and say that this rollout is not to be trained on.
    check_after_solve -- the checks of the settings that act once a run is solved.

Why: a policy trained on past its solve is nearly deterministic, and an update that flips
one decision can send every episode into a loop to the step limit; the runs fall below 0.9
success some updates after such an update. The rollouts show it first as longer episodes.
An update whose next rollout's episodes are on average ``solved_guard`` times longer than
the median of the last rollouts that passed (:data:`WINDOW`), or succeed less than 0.9 of
the time, or none of which ends (where they end well within a rollout), is undone: the
policy and Adam's state go back to the last policy whose rollout passed, and the failing
rollout is thrown away untrained. The median is of recent rollouts, not of the whole hold:
episodes shorten a great deal while success holds, and a yardstick from the hold's start
lets a policy twice as slow as the one before it pass.
"""

from __future__ import annotations

import copy
import statistics
from dataclasses import dataclass, field

from taskdecomp.train.config import ConfigError
from taskdecomp.train.metrics import SOLVED, solved_for

__all__ = ["WINDOW", "Guard", "check_after_solve", "guard_hold", "judge"]

#: how many of the last rollouts that passed the median episode length is taken over
WINDOW = 10


@dataclass
class Guard:
    #: the mean episode lengths of the last WINDOW rollouts that passed; None until the hold
    lengths: list[float] | None = None
    #: the last policy whose rollout passed: {"policy": ..., "optimizer": ...} state dicts
    good: dict | None = None
    #: the updates whose rollout failed, each undoing the update before it
    undone: list[int] = field(default_factory=list)


def guard_hold(config) -> int:
    """The hold after which the guard acts: solved_hold, else stop_when_solved's in a run
    trained on past it (stop_when_optimal); 0: the run never trains past a hold."""
    return config.solved_hold or (config.stop_when_solved if config.stop_when_optimal else 0)


def judge(guard: Guard, rows: list[dict], config, policy) -> bool:
    """After a rollout whose row is ``rows[-1]``: whether to train on it. Arms the guard at
    the end of the hold, keeps ``policy`` as the good one after a rollout that passes, and
    after one that fails puts the good one back in ``policy`` (and its optimizer)."""
    hold = guard_hold(config)
    if guard.lengths is None:
        if not hold or solved_for(rows) < hold:
            return True
        lengths = [row["length_mean"] for row in rows[-hold:] if row["length_mean"] is not None]
        guard.lengths = lengths[-WINDOW:]
    elif _passes(rows[-1], statistics.median(guard.lengths) * config.solved_guard,
                 config.frames_per_proc):  # fmt: skip
        if rows[-1]["length_mean"] is not None:
            guard.lengths = [*guard.lengths, rows[-1]["length_mean"]][-WINDOW:]
    else:
        assert guard.good is not None
        policy.load_state_dict(guard.good["policy"])
        policy.optimizer.load_state_dict(guard.good["optimizer"])
        guard.undone.append(int(rows[-1]["update"]))
        return False
    guard.good = {
        "policy": copy.deepcopy(policy.state_dict()),
        "optimizer": copy.deepcopy(policy.optimizer.state_dict()),
    }
    return True


def _passes(row: dict, longest: float, rollout_steps: int) -> bool:
    if row["success_rate"] is None:  # no episode ended in the rollout
        return longest >= rollout_steps
    return row["success_rate"] >= SOLVED and row["length_mean"] <= longest


def check_after_solve(config) -> None:
    """Raise ConfigError for solved_learning_rate, solved_hold or solved_guard set so that
    they could not act, saying what to set."""
    hold = guard_hold(config)
    rate, guard = config.solved_learning_rate, config.solved_guard
    if rate is not None and (rate <= 0 or not hold or config.anneal_lr):
        raise ConfigError(
            f"solved_learning_rate {rate} needs to be positive, {_HOLD} and a constant "
            "learning rate (no anneal_lr)"
        )
    if guard:
        needs = [] if guard >= 1 else ["a factor of 1 or more"]
        needs += [] if hold else [_HOLD]
        if config.algorithm != "recurrent-ppo":
            needs.append(f"the recurrent-ppo algorithm (not {config.algorithm})")
        if needs:
            raise ConfigError(f"solved_guard {guard} needs " + " and ".join(needs))
    if config.solved_hold and rate is None and not guard:
        raise ConfigError(
            f"solved_hold {config.solved_hold} is the hold before solved_learning_rate or "
            "solved_guard: give one of them too, or leave solved_hold out"
        )


_HOLD = (
    "a hold to start after (solved_hold, or stop_when_solved with stop_when_optimal to "
    "train on past it)"
)
