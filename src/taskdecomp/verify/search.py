"""Theorem 1 for an instance: breadth-first search over the product of the simulator's DFA and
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

DEFAULT_STATE_BUDGET = 2_000_000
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


def _shortest_length(dfa, start, subtasks, budget: int, bound: Bound):
    """A*'s optimum length from ``start``, or None (no solution), or -1 (the budget ran
    out)."""
    n = len(subtasks) if subtasks else 0
    root = (start, 0)
    best = {root: 0}
    counter = itertools.count()
    frontier = [(bound(start, 0), next(counter), 0, root)]
    while frontier:
        _, _, cost, node = heapq.heappop(frontier)
        if cost > best[node]:
            continue
        if node[1] == n and dfa.is_goal(node[0]):
            return cost
        if len(best) > budget:
            return -1
        for _, child in _successors(dfa, subtasks, n, node):
            if cost + 1 < best.get(child, cost + 2):
                best[child] = cost + 1
                heapq.heappush(frontier, (cost + 1 + bound(*child), next(counter), cost + 1, child))
    return None


def solve(
    dfa: SceneDFA,
    start: DFAState,
    subtasks: tuple[SubTask, ...] | None,
    budget: int = DEFAULT_STATE_BUDGET,
) -> Solution | SearchFailure:
    """The shortest solution from ``start``. With ``subtasks``: the product with the
    sub-task counter, the shield on (a manipulation that does not complete the current
    sub-task changes nothing), the goal reached with every sub-task done. With None: the goal
    alone, no shield; toggles that close a door or container are left out, since a goal of
    Definition 8 needs nothing closed and closing only makes re-opening possible (the length
    is the same, and the state space grows with the doors rather than their subsets).

    A* with :class:`Bound` finds the optimum length L; then a breadth-first search that
    drops every node whose depth plus bound passes L returns the solution the plain
    breadth-first search returns (the first in the order of the actions): every node of a
    shortest path, and of the first shortest path to any such node, has depth plus bound at
    most L, so the pruning removes none of them. When L is not found within the budget, the
    plain search runs, for its reason."""
    bound = Bound(dfa, subtasks)
    length = _shortest_length(dfa, start, subtasks, budget, bound)
    if length == -1:
        return SearchFailure(
            f"not proven within {budget:,} states (raise the budget, --budget)", budget, True
        )
    return _breadth_first(
        dfa, start, subtasks, budget, bound if length is not None else None, length
    )


def _breadth_first(dfa, start, subtasks, budget, bound, limit) -> Solution | SearchFailure:
    n = len(subtasks) if subtasks else 0
    root = (start, 0)
    parent: dict[tuple[DFAState, int], tuple[tuple[DFAState, int], HomeActions] | None] = {
        root: None
    }
    depth = {root: 0}
    frontier = deque([root])
    furthest = 0
    if root[1] == n and dfa.is_goal(start):
        return _unwind(parent, root, 1)
    while frontier:
        node = frontier.popleft()
        for action, child in _successors(dfa, subtasks, n, node):
            if child in parent:
                continue
            if bound is not None and depth[node] + 1 + bound(*child) > limit:
                continue
            parent[child] = (node, action)
            depth[child] = depth[node] + 1
            furthest = max(furthest, child[1])
            if dfa.is_goal(child[0]) and child[1] == n:
                return _unwind(parent, child, len(parent))
            frontier.append(child)
        if len(parent) > budget:
            return SearchFailure(
                f"not proven within {budget:,} states (raise the budget, --budget)",
                len(parent), True, furthest,
            )  # fmt: skip
    if subtasks:
        reason = (
            f"sub-task {furthest + 1} of {n}, '{subtasks[min(furthest, n - 1)].text}', is "
            f"never completed in any of the {len(parent):,} states reachable with the shield on"
            if furthest < n
            else "every sub-task is done but the goal is never reached afterwards"
        )
    else:
        reason = f"no state of the {len(parent):,} reachable from the start reaches the goal"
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
