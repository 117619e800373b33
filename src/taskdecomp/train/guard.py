"""The solved guard: once a run is solved, an update whose policy then does worse is undone.

Holds:
    Guard -- the guard's state (the frames per episode of the last rollouts that passed,
        the policies of the last rollouts that passed with their optimizer states, the
        updates undone), kept in the run's checkpoints.
    Holds -- the hold rule, in one place: after how many updates of success >= 0.9 a run
        stops, a near-optimal check may stop it, and the solved settings (the learning rate
        once solved, the guard) take over.
    GuardRule -- the guard's own settings (factor, hold, frames per update, patience).
    judge -- after a rollout: arm the guard, keep the policy that passed, or put an earlier
        one back and say that this rollout is not to be trained on.
    check_after_solve -- the checks of the settings that act once a run is solved.

Why: a policy trained on past its solve is nearly deterministic, and an update that flips
one decision can send episodes into a loop to the step limit; the runs fall below 0.9
success some updates later. A rollout shows it first in its frames per ended episode
(the rollout's frames over the episodes that ended in it): a looping env plays frames and
ends nothing, where the mean length of the episodes that ended leaves it out until its
episode ends, up to the step limit later.

A rollout fails when its frames per episode are ``solved_guard`` times the median of the
last :data:`WINDOW` rollouts that passed, or its episodes succeed less than 0.9 of the
time. The updates since are undone: the policy and Adam's state go back to the best of
the policies of the last :data:`DELAY` rollouts that passed (the fewest frames per
episode; the last one is not always best, since a policy going wrong can pass a rollout
before one fails), and the failing rollout is thrown away untrained. A policy put back
whose own rollouts go on failing is trained on again after as many rollouts as the
longest episode spans (the episodes it inherits from the policy undone have ended by
then): it is then not the envs that the policy undone left behind, but the policy. The
guard then lets every update stand until a rollout passes again. With ``guard_forget``
the LSTM's memory of the episodes in progress is cleared as a policy is put back (the
SolvedGuard callback): it was written by the policy undone, and the policy put back can
loop on with it where the undone one looped.
"""

from __future__ import annotations

import copy
import math
import statistics
from dataclasses import dataclass, field

from taskdecomp.train.config import ConfigError
from taskdecomp.train.metrics import SOLVED, solved_for

__all__ = ["DELAY", "WINDOW", "Guard", "GuardRule", "Holds", "check_after_solve", "judge"]

#: how many of the last rollouts that passed the yardstick's median is taken over
WINDOW = 10
#: a failing rollout puts back the best of the policies of the last DELAY rollouts that passed
DELAY = 5


@dataclass
class Guard:
    #: frames per ended episode of the last WINDOW rollouts that passed; None until the hold
    yardstick: list[float] | None = None
    #: the policies of the last DELAY rollouts that passed, oldest first: their state dicts
    #: and their rollout's frames per episode, {"policy": ..., "optimizer": ..., "measure": ...}
    kept: list[dict] = field(default_factory=list)
    #: the updates whose rollout failed, each undoing the updates since the policy put back
    undone: list[int] = field(default_factory=list)
    #: the rollouts failed in a row by the policy put back
    failing: int = 0
    #: the updates at which a policy put back that kept failing was trained on again, the
    #: guard standing aside until a rollout passed
    released: list[int] = field(default_factory=list)


@dataclass(frozen=True)
class Holds:
    """A run's holds, each in updates of success >= 0.9 (0: none).

    Attributes:
        stop: the stop once success has held (stop_when_solved; none with a near-optimal
            stop, which stops at a check instead).
        check: the hold a near-optimal check must follow to stop the run (stop_when_solved).
        after: the hold after which the learning rate once solved and the guard act:
            solved_hold, else stop_when_solved's in a run trained on past it
            (stop_when_optimal); 0: the run never trains past a hold.
    """

    stop: int
    check: int
    after: int

    @classmethod
    def of(cls, config) -> Holds:
        optimal = bool(config.stop_when_optimal)
        solved = config.stop_when_solved
        return cls(
            stop=0 if optimal else solved,
            check=solved,
            after=config.solved_hold or (solved if optimal else 0),
        )


@dataclass(frozen=True)
class GuardRule:
    """The guard's settings: a rollout fails at ``factor`` times the yardstick's frames per
    episode; the guard arms once success has held ``hold`` updates; an update is ``frames``
    frames; a policy put back is trained on again after failing ``patience`` rollouts."""

    factor: float
    hold: int
    frames: int
    patience: int

    @classmethod
    def of(cls, config) -> GuardRule:
        """A run's rule: solved_guard, the hold after which it acts (Holds.after), and as
        many rollouts as the longest episode spans."""
        return cls(
            factor=config.solved_guard,
            hold=Holds.of(config).after,
            frames=config.frames_per_update,
            patience=math.ceil(config.max_steps / config.n_steps),
        )


def frames_per_episode(row: dict, frames: int) -> float:
    """An update's ``frames`` over the episodes that ended in it (inf: none ended)."""
    return frames / row["episodes"] if row["episodes"] else math.inf


def judge(guard: Guard, rows: list[dict], rule: GuardRule, policy) -> bool:
    """After a rollout whose row is ``rows[-1]``: whether to train on it. Arms the guard at
    the end of the hold, keeps ``policy`` after a rollout that passes, and after one that
    fails puts the best policy kept back in ``policy`` (and its optimizer)."""
    hold, frames = rule.hold, rule.frames
    measure = frames_per_episode(rows[-1], frames)
    update = int(rows[-1]["update"])
    if guard.yardstick is None:
        if not hold or solved_for(rows) < hold:
            return True
        ended = [row for row in rows[-hold:] if row["episodes"]]
        guard.yardstick = [frames_per_episode(row, frames) for row in ended[-WINDOW:]]
    elif _passes(rows[-1], measure, guard.yardstick, rule.factor):
        guard.yardstick = [*guard.yardstick, measure][-WINDOW:]
        guard.failing = 0
    elif not guard.kept:  # released: trained on until a rollout passes again
        return True
    elif guard.failing >= rule.patience:
        guard.released.append(update)  # the policy put back fails on its own: train it
        guard.kept, guard.failing = [], 0
        return True
    else:
        back = min(guard.kept, key=lambda kept: kept["measure"])
        policy.load_state_dict(back["policy"])
        policy.optimizer.load_state_dict(back["optimizer"])
        guard.kept = [back]
        guard.failing += 1
        guard.undone.append(update)
        return False
    snapshot = {
        "policy": copy.deepcopy(policy.state_dict()),
        "optimizer": copy.deepcopy(policy.optimizer.state_dict()),
        "measure": measure,
    }
    guard.kept = [*guard.kept, snapshot][-DELAY:]
    return True


def check_after_solve(config) -> None:
    """Raise ConfigError for solved_learning_rate, solved_hold or solved_guard set so that
    they could not act, saying what to set."""
    hold = Holds.of(config).after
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
    if config.guard_forget and not guard:
        raise ConfigError(
            "guard_forget clears the memory when the solved guard puts a policy back: give "
            "solved_guard too, or leave guard_forget out"
        )
    if config.solved_hold and rate is None and not guard:
        raise ConfigError(
            f"solved_hold {config.solved_hold} is the hold before solved_learning_rate or "
            "solved_guard: give one of them too, or leave solved_hold out"
        )


_HOLD = (
    "a hold to start after (solved_hold, or stop_when_solved with stop_when_optimal to "
    "train on past it)"
)


def _passes(row: dict, measure: float, yardstick: list[float], factor: float) -> bool:
    """Whether a rollout (its row, its frames per episode) passes the yardstick."""
    return (
        row["success_rate"] is not None
        and row["success_rate"] >= SOLVED
        and measure <= statistics.median(yardstick) * factor
    )
