"""The sub-task rules of Section 2.7b on the simulator's DFA state, and Algorithm 1's rewards.

Holds:
    completes -- whether a step from o^p to o^c satisfies a sub-task's rule.
    ACTION_OF_VERB -- the one MiniGrid action that can satisfy each rule (Lemma 3).
    subtask_reward -- Algorithm 1: 10 / (n' - t + 1) for sub-task t of n', 100 for the last.
    time_factor -- MiniGrid's 1 - 0.9 * steps / max_steps, applied to every reward.
    potential -- Phi(t), the sub-task progress used for potential-based shaping.

Rules (o^p before the step, o^c after, both of the sub-task's object):
    open     R1.1  status not open -> open (a locked door opened with its key counts)
    close    R1.2  open -> closed
    take     R2.1  not carried -> carried
    put      R2.2  carried -> not carried, on the target support
    insert   R2.3  carried -> not carried, in the target container
    drop     R2.4  carried -> not carried, on the floor (ours: faithful plans need it)
"""

from __future__ import annotations

from taskdecomp.planner.subtasks import SubTask
from taskdecomp.simulator.env import HomeActions
from taskdecomp.simulator.state import ObjectState, ObjectView

__all__ = ["ACTION_OF_VERB", "completes", "potential", "subtask_reward", "time_factor"]

ACTION_OF_VERB = {
    "open": HomeActions.toggle,
    "close": HomeActions.toggle,
    "take": HomeActions.pickup,
    "put": HomeActions.drop,
    "insert": HomeActions.drop,
    "drop": HomeActions.drop,
}


def completes(
    subtask: SubTask, before: ObjectState | ObjectView, after: ObjectState | ObjectView
) -> bool:
    """Whether the change from ``before`` to ``after`` satisfies the sub-task's rule."""
    verb = subtask.verb
    if verb == "open":
        return before.status != "open" and after.status == "open"
    if verb == "close":
        return before.status == "open" and after.status == "closed"
    if verb == "take":
        return not before.carried and after.carried
    if not (before.carried and not after.carried):
        return False
    if verb in ("put", "insert"):
        return after.holder == subtask.target
    return after.holder is None  # drop


def subtask_reward(t: int, n: int) -> float:
    """Algorithm 1's reward for completing sub-task t (1-based) of n, before the time factor."""
    if not 1 <= t <= n:
        raise ValueError(f"sub-task {t} of {n}: t must be 1..{n}")
    return 100.0 if t == n else 10.0 / (n - t + 1)


def time_factor(steps: int, max_steps: int) -> float:
    """MiniGrid's 1 - 0.9 * steps / max_steps (the seed code's max_steps is 1000)."""
    return 1.0 - 0.9 * (steps / max_steps)


def potential(done: int, n: int) -> float:
    """Phi after ``done`` sub-tasks: the dense rewards of the sub-tasks done, but the last
    (whose 100 is the goal reward), so shaping gives the dense signal with Ng et al.'s
    guarantee that the optimal policy does not change."""
    return sum(subtask_reward(t, n) for t in range(1, min(done, n - 1) + 1))
