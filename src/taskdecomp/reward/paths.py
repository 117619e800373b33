"""Keep the ways open (ours): the shield also blocks a drop that would cut the agent off.

Holds:
    KeepPaths -- the add-on wrapper over a SubTaskReward.
    cuts_off -- whether dropping what the agent carries ahead of it would leave the target
        of a sub-task still to do, which it can reach now, out of its reach.

Why: with the shield on, a thing dropped in front of a door (or in a one-cell passage)
cannot be taken again until its sub-task comes, and a sub-task behind it never does: the
episode runs to its step limit with no way to progress. In the generated houses, where a
key or the object is put down on the way, the long failing episodes of the dense reward end
that way. Blocking such a drop removes those dead ends and leaves every other drop:
what no sub-task left needs may be closed off (the optimum may do it: verify's solutions go
through).
"""

from __future__ import annotations

from collections.abc import Sequence

import gymnasium as gym

from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.navigation import target_cell
from taskdecomp.reward.wrapper import core_of
from taskdecomp.scene.geometry import as_cell
from taskdecomp.scene.model import Cell
from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.simulator.navigation import Doors, distances, neighbours

__all__ = ["KeepPaths", "cuts_off"]


def _reach(env: SceneEnv, blocked: Cell | None) -> set[Cell]:
    """The cells the agent can walk to from where it stands, a door of any state crossed (a
    closed or locked one opens on the way); ``blocked`` counts as a wall."""
    avoid = () if blocked is None else (blocked,)
    return set(distances(env, [as_cell(env.agent_pos)], Doors.ANY, avoid))


def cuts_off(env: SceneEnv, action: int, subtasks: Sequence[SubTask]) -> bool:
    """Whether ``action`` drops the carried thing on the floor ahead where it leaves the
    target of one of ``subtasks`` (the ones left: a door, a holder, a thing on the floor),
    which the agent can reach now, out of reach. Closing off what no sub-task left needs is
    allowed: the optimum may do it."""
    if action != HomeActions.drop or env.carrying is None:
        return False
    front = as_cell(env.front_pos)
    if env.grid.get(*front) is not None:
        return False  # into a holder, or no drop at all: the floor stays as it is
    targets = {cell for sub in subtasks if (cell := target_cell(env, sub)) is not None}
    if not targets:
        return False
    before, after = _reach(env, None), _reach(env, front)
    if len(after) == len(before) - 1:
        return False  # nothing but the cell it lands on is lost
    for target in targets:
        spots = {target, *neighbours(target)}
        if spots & before and not spots & after:
            return True
    return False


class KeepPaths(gym.Wrapper):
    """Adds :func:`cuts_off`, over the sub-tasks not yet done, to the shield's rules of the
    SubTaskReward inside: such a drop is blocked before it happens (the step counts, nothing
    changes)."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        core_of(env).blockers.append(_Rule(core_of(env)))


class _Rule:
    """:func:`cuts_off` over the sub-tasks the core has not done yet (an object, not a
    closure: the env is pickled with a run's checkpoint)."""

    def __init__(self, core) -> None:
        self.core = core

    def __call__(self, env: SceneEnv, action: int) -> bool:
        return cuts_off(env, action, self.core.subtasks[self.core.done :])
