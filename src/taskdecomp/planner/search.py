"""Exact breadth-first search over the TextWorld game: the true shortest plan, or why none.

Holds:
    shortest_plan -- BFS from the start state to the quest's goal.
    SearchResult -- the plan (or None), states explored, time, and the reason when impossible.
    ImpossibleTaskError, SearchBudgetError -- raised by ``require_plan``.

The search leaves out 'close' commands. No shortest plan uses one: closing only makes
'open' (and 'lock', which MiniGrid lacks) applicable again, and a goal of Definition 8 asks for
no closed thing, so dropping a close and the re-open after it gives a shorter valid plan. The
length and the reachable goals are the same as with them, and the state space grows with
the doors instead of with their subsets.

A state is the game's facts and the order of the things on each holder: MiniGrid takes from
a holder's top only (:mod:`taskdecomp.planner.stacks`), as the other planners do; without
the stacks (``stacks=False``) it searches TextWorld's rules alone, which let any thing be
taken. Nor does it drop a thing where that would block the way (a corridor one cell wide:
:meth:`~taskdecomp.planner.model.TextWorldModel.sets_down_in_the_way`), as the planners do not.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from taskdecomp.errors import TaskdecompError

if TYPE_CHECKING:  # annotations only: importing the search loads no TextWorld
    from taskdecomp.planner.model import Facts, TextWorldModel

__all__ = [
    "ImpossibleTaskError",
    "SearchBudgetError",
    "SearchResult",
    "require_plan",
    "shortest_plan",
]

DEFAULT_BUDGET = 1_000_000


class ImpossibleTaskError(TaskdecompError):
    """No sequence of commands reaches the goal; the message says what cannot be reached."""


class SearchBudgetError(TaskdecompError):
    """The search ran out of its state budget before finishing."""


@dataclass(frozen=True)
class SearchResult:
    plan: tuple[str, ...] | None
    states_explored: int
    seconds: float
    reason: str | None = None
    exhausted_budget: bool = False

    @property
    def length(self) -> int | None:
        return None if self.plan is None else len(self.plan)


def shortest_plan(
    model: TextWorldModel, budget: int = DEFAULT_BUDGET, stacks: bool = True
) -> SearchResult:
    """Breadth-first search; ties between shortest plans go to the alphabetically first.
    ``stacks``: a take from a holder only of its top thing (see the module docstring)."""
    from taskdecomp.planner.stacks import Stacks

    started = time.perf_counter()
    order = Stacks(model.text_game.scene, []) if stacks else None
    root: tuple[Facts, tuple] = (model.start, order.start if order else ())
    parent: dict[tuple[Facts, tuple], tuple[tuple[Facts, tuple], str] | None] = {root: None}
    frontier = deque([root])
    goal = root if model.is_goal(model.start) else None
    while frontier and goal is None:
        node = frontier.popleft()
        facts, held = node
        for transition in model.transitions(facts):
            command = transition.command
            if command.startswith("close ") or (order and not order.allows(held, command)):
                continue
            if model.sets_down_in_the_way(facts, command):
                continue  # as the planners: nothing set down where it blocks the way
            child = (transition.target, order.after(held, command) if order else held)
            if child in parent:
                continue
            parent[child] = (node, command)
            if model.is_goal(transition.target):
                goal = child
                break
            frontier.append(child)
        if len(parent) > budget:
            return SearchResult(
                None,
                len(parent),
                time.perf_counter() - started,
                f"the search stopped after {budget:,} states without reaching the goal",
                exhausted_budget=True,
            )
    seconds = time.perf_counter() - started
    if goal is None:
        reached = dict.fromkeys(facts for facts, _ in parent)
        return SearchResult(None, len(parent), seconds, _why_unreachable(model, reached))
    plan: list[str] = []
    node = goal
    while (step := parent[node]) is not None:
        node, command = step
        plan.append(command)
    return SearchResult(tuple(reversed(plan)), len(parent), seconds)


def _why_unreachable(model: TextWorldModel, reached: Mapping[Facts, object]) -> str:
    """Which goal facts no reachable state has, and which doors, rooms and containers stay
    out of reach."""
    ever = set().union(*reached)
    ever_named = model.named_facts(frozenset(ever))
    missing = [model.readable(f) for f in model.goal_facts if f not in ever]
    start = model.named_facts(model.start)
    blockers = []
    for fact in sorted(start):
        if fact[0] == "locked" and ("closed", fact[1]) not in ever_named:
            keys = [f[1] for f in start if f[0] == "match" and f[2] == fact[1]]
            where = [f[2] for f in ever_named if f[0] == "at" and keys and f[1] == keys[0]]
            blockers.append(
                f"door '{fact[1]}' is never unlocked (its key {', '.join(keys) or '(none)'} "
                f"is only ever in: {', '.join(sorted(set(where))) or 'no reachable room'})"
            )
    rooms = sorted({f[2] for f in start if f[0] == "at" and f[1] not in ("P",)})
    unreached_rooms = [r for r in rooms if ("at", "P", r) not in ever_named]
    if unreached_rooms:
        blockers.append(f"the player never reaches: {', '.join(unreached_rooms)}")
    text = "no command sequence reaches the goal"
    if missing:
        text += f": never true in any of the {len(reached):,} reachable states: " + ", ".join(
            missing
        )
    if blockers:
        text += "; " + "; ".join(blockers)
    return text


def require_plan(result: SearchResult, label: str) -> tuple[str, ...]:
    """The plan, or the typed error that says why there is none."""
    if result.exhausted_budget:
        raise SearchBudgetError(f"{label}: {result.reason}; raise the budget (--budget)")
    if result.plan is None:
        raise ImpossibleTaskError(f"{label}: the task cannot be done: {result.reason}")
    return result.plan
