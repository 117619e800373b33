"""Theorem 1 for an instance: the shortest solutions in the product of the simulator's DFA and
the sub-task counter.

Holds:
    solve -- the shortest MiniGrid action sequence that completes the sub-tasks in order
        under the shield (or, with no sub-tasks, reaches the goal with no shield), from one
        start state; with its length and the return it earns.
    Solution, SearchFailure -- what ``solve`` returns.
    returns_of -- the undiscounted dense and sparse returns of an action sequence.
"""

from __future__ import annotations

import heapq
import itertools
from collections import deque
from dataclasses import dataclass

from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.rules import completes, subtask_reward, time_factor
from taskdecomp.simulator.env import MANIPULATION, HomeActions
from taskdecomp.verify.bound import Bound
from taskdecomp.verify.dfa import DFAState, SceneDFA

__all__ = ["DEFAULT_STATE_BUDGET", "SearchFailure", "Solution", "returns_of", "solve"]

DEFAULT_STATE_BUDGET = 200_000
ACTIONS = tuple(HomeActions)


@dataclass(frozen=True)
class Solution:
    actions: tuple[HomeActions, ...]
    #: step (1-based) at which each sub-task was completed
    completions: tuple[int, ...]
    states_explored: int

    @property
    def length(self) -> int:
        return len(self.actions)


@dataclass(frozen=True)
class SearchFailure:
    reason: str
    states_explored: int
    exhausted_budget: bool = False
    #: the most sub-tasks any reachable state completes
    furthest: int = 0
    #: with the budget spent: no solution is shorter (A*'s least estimate left to search)
    lower: int | None = None


def returns_of(completions: tuple[int, ...], n: int, steps: int, max_steps: int) -> dict:
    """Undiscounted returns of an episode that completes sub-task t at step completions[t-1]
    and reaches the goal at ``steps``: dense (Algorithm 1) and sparse."""
    dense = sum(
        subtask_reward(t, n) * time_factor(k, max_steps)
        for t, k in enumerate(completions[: n - 1], start=1)
    )
    goal = 100.0 * time_factor(steps, max_steps)
    return {"dense": dense + goal, "sparse": goal}


def _successors(dfa, subtasks, n, node):
    state, done = node
    for action in ACTIONS:
        after = dfa.step(state, action)
        if after == state:
            continue
        progress = done
        if (
            not subtasks
            and (dfa.spec is None or dfa.spec.reach is not None)  # a final state of placements
            and action == HomeActions.toggle
            and _closes(state, after)
        ):
            continue  # closing only makes re-opening possible: no shortest path closes
        if subtasks and action in MANIPULATION:
            current = subtasks[done] if done < n else None
            if current is None or not completes(
                current,
                dfa.object_state(state, current.object),
                dfa.object_state(after, current.object),
            ):
                continue  # the shield undoes it
            progress = done + 1
        yield action, (after, progress)


def solve(
    dfa: SceneDFA,
    start: DFAState,
    subtasks: tuple[SubTask, ...] | None,
    budget: int = DEFAULT_STATE_BUDGET,
    known: Solution | None = None,
) -> Solution | SearchFailure:
    """The shortest solution from ``start``. With ``subtasks``: the product with the
    sub-task counter, the shield on (a manipulation that does not complete the current
    sub-task changes nothing), the goal reached with every sub-task done. With None: the goal
    alone, no shield; toggles that close a door or container are left out, since a goal of
    Definition 8 needs nothing closed and closing only makes re-opening possible (the length
    is the same, and the state space grows with the doors rather than their subsets).

    A* with :class:`Bound`, which is admissible, and reopening a state reached more cheaply:
    the first goal taken from the frontier is the optimum. Among states of equal estimate
    the deepest goes first (fewer states on the last plateau) and then the first pushed,
    so the solution is the same on every run. Its length is the plain breadth-first
    search's (``tests/verify`` compares them); ``budget`` caps the states kept.

    ``known``, a solution found another way (the sub-tasks' one, for the goal alone), ends
    the search as soon as no state left can lead to a shorter one: it is then returned."""
    bound = Bound.of(dfa, subtasks)
    n = len(subtasks) if subtasks else 0
    root = (start, 0)
    best = {root: 0}
    parent: dict = {root: None}
    counter = itertools.count()
    frontier = [(bound(start, 0), 0, next(counter), root)]
    furthest = 0
    while frontier:
        estimate, depth, _, node = heapq.heappop(frontier)
        cost = -depth
        if cost > best[node]:
            continue
        if known is not None and estimate >= known.length:
            return Solution(known.actions, () if subtasks is None else known.completions,
                            len(best))  # fmt: skip
        if node[1] == n and dfa.is_goal(node[0]):
            return _unwind(parent, node, len(best))
        if len(best) > budget:
            # every shortest solution has a state on the frontier whose estimate is at most
            # its length (the bound is admissible), and this one's is the least there
            return SearchFailure(_not_proven(budget), len(best), True, furthest, estimate)
        for action, child in _successors(dfa, subtasks, n, node):
            if cost + 1 < best.get(child, cost + 2):
                best[child], parent[child] = cost + 1, (node, action)
                furthest = max(furthest, child[1])
                heapq.heappush(
                    frontier, (cost + 1 + bound(*child), -cost - 1, next(counter), child)
                )
    return SearchFailure(_no_solution(subtasks, furthest, len(best)), len(best), False, furthest)


def _not_proven(budget: int) -> str:
    return f"not proven within {budget:,} states (raise the budget, --budget)"


def _no_solution(subtasks, furthest: int, explored: int) -> str:
    if subtasks:
        n = len(subtasks)
        if furthest < n:
            return (
                f"sub-task {furthest + 1} of {n}, '{subtasks[min(furthest, n - 1)].text}', is "
                f"never completed in any of the {explored:,} states reachable with the shield on"
            )
        return "every sub-task is done but the goal is never reached afterwards"
    return f"no state of the {explored:,} reachable from the start reaches the goal"


def _breadth_first(dfa, start, subtasks, budget) -> Solution | SearchFailure:
    """The plain breadth-first search over single actions: the reference ``solve`` is
    tested against."""
    n = len(subtasks) if subtasks else 0
    root = (start, 0)
    parent: dict[tuple[DFAState, int], tuple[tuple[DFAState, int], HomeActions] | None] = {
        root: None
    }
    frontier = deque([root])
    furthest = 0
    if root[1] == n and dfa.is_goal(start):
        return _unwind(parent, root, 1)
    while frontier:
        node = frontier.popleft()
        for action, child in _successors(dfa, subtasks, n, node):
            if child in parent:
                continue
            parent[child] = (node, action)
            furthest = max(furthest, child[1])
            if dfa.is_goal(child[0]) and child[1] == n:
                return _unwind(parent, child, len(parent))
            frontier.append(child)
        if len(parent) > budget:
            return SearchFailure(_not_proven(budget), len(parent), True, furthest)
    reason = _no_solution(subtasks, furthest, len(parent))
    return SearchFailure(reason, len(parent), False, furthest)


def _closes(state: DFAState, after: DFAState) -> bool:
    return any(
        a == "open" and b == "closed" for a, b in zip(state.status, after.status, strict=True)
    )


def _unwind(parent, node, explored: int) -> Solution:
    actions, progress = [], []
    while parent[node] is not None:
        previous, action = parent[node]
        actions.append(action)
        progress.append(node[1] > previous[1])
        node = previous
    actions.reverse()
    progress.reverse()
    completions = tuple(step for step, advanced in enumerate(progress, start=1) if advanced)
    return Solution(tuple(actions), completions, explored)
