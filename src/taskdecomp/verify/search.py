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
from taskdecomp.scene.geometry import STEPS, cheapest
from taskdecomp.simulator.env import MANIPULATION, HomeActions
from taskdecomp.simulator.navigation import distances_to_face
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


class _Bound:
    """An admissible estimate of the actions left to the goal (A* reopens a state reached
    more cheaply, so admissible is enough for its optimum, and for the pruned breadth-first
    search, which keeps every node of depth plus estimate within the optimum).

    With sub-tasks: one manipulation for each sub-task left, plus the forward moves from the
    agent to a cell facing the current sub-task's target (the door or container, the holder
    or cell of the object to take, the support or container to put into;
    :func:`~taskdecomp.simulator.navigation.distances_to_face`, with doors crossable and
    movables ignored, so never more than the real walk). A move changes the walk by at most
    one, and a manipulation that completes a sub-task is made facing its target (walk 0), so
    the estimate falls by at most one per action.

    The goal alone: 0 once the object is on its support (only a walk to the room can be
    left); else the object needs a put, a toggle for each door not open on the fewest-such
    way to the object's room and to the support's (the larger of the two), and a take
    unless held,
    the walk to face it, and from there the walk to face the support (from the cell next to
    the object nearest to the support: the agent takes it facing it from one of them); a held
    object needs the walk to face the support and the put. A take falls by at most one (its
    own action: the agent stands next to the object), and dropping a held object in front
    keeps the estimate within one of what it was, since the object then lies next to the
    agent, whose neighbours are within two moves of the object's.
    """

    def __init__(self, dfa: SceneDFA, subtasks: tuple[SubTask, ...] | None) -> None:
        self.dfa, self.subtasks = dfa, subtasks
        self.fields: dict = {}
        self.onwards: dict = {}
        self.memo: dict = {}
        self.support = dfa.scene.object(dfa.task.support).cell
        self.locks = self._locks()

    def _locks(self) -> list:
        """(door object, its key's name, room -> the side of the door it is on) for each door
        that starts locked and whose key is not the task's object; the sides only where the
        door is the one way between them (else the rooms all get the same side)."""
        scene = self.dfa.scene
        keys = {k.color: k.name for k in scene.keys}
        found = []
        for door_object in scene.door_objects:
            key = keys.get(door_object.color)
            if door_object.state != "locked" or key is None or key == self.dfa.task.object:
                continue
            door = scene.door(door_object.name)
            side = {door.rooms[0]: 0}
            frontier = [door.rooms[0]]
            while frontier:
                room = frontier.pop()
                for other in scene.doors:
                    if other.name == door.name or room not in other.rooms:
                        continue
                    there = other.rooms[1] if other.rooms[0] == room else other.rooms[0]
                    if there not in side:
                        side[there] = 0
                        frontier.append(there)
            sides = {r.name: side.get(r.name, 1) for r in scene.rooms}
            found.append((door_object, key, sides))
        return found

    def field(self, cell):
        if cell not in self.fields:
            self.fields[cell] = distances_to_face(self.dfa.scene, cell)
        return self.fields[cell]

    def walk(self, agent, target) -> int:
        return self.field(target).get(agent, 0)

    def _where(self, state: DFAState, name: str):
        """The cell of a movable (its holder's when held), None when carried."""
        m = self.dfa.movable_index[name]
        if state.carrying == m:
            return None
        floor = state.floor[m]
        if floor is not None:
            return floor
        return next(self.dfa.holders[h].cell for h, items in enumerate(state.held) if m in items)

    def _closed(self, state: DFAState, holder: int) -> int:
        """1 when holder ``holder`` is a closed container (a toggle before using it)."""
        switch = self.dfa.container_switch.get(holder)
        return int(switch is not None and state.status[switch] == "closed")

    def _shut(self, state: DFAState, name: str) -> int:
        """1 when the movable ``name`` lies in a closed container, else 0."""
        m = self.dfa.movable_index[name]
        holder = next((h for h, items in enumerate(state.held) if m in items), None)
        return 0 if holder is None else self._closed(state, holder)

    def __call__(self, state: DFAState, done: int) -> int:
        key = (state, done)
        known = self.memo.get(key)
        if known is None:
            known = self.memo[key] = self._estimate(state, done)
        return known

    def _estimate(self, state: DFAState, done: int) -> int:
        if self.subtasks:
            n = len(self.subtasks)
            if done >= n:
                return 0
            sub = self.subtasks[done]
            if sub.verb in ("open", "close"):
                target = self.dfa.scene.object(sub.object).cell
            elif sub.verb in ("put", "insert") and sub.target:
                target = self.dfa.scene.object(sub.target).cell
            elif sub.verb == "take":
                target = self._where(state, sub.object)
            else:
                target = None
            return (n - done) + (self.walk(state.agent, target) if target is not None else 0)
        dfa = self.dfa
        if dfa.goal_object in state.held[dfa.goal_support]:
            return 0  # in place already: what is left is a walk, bounded below by nothing
        where = self._where(state, self.dfa.task.object)
        here = dfa.scene.room_of(state.agent)
        toggles = self._toggles(state, here)
        support_room = dfa.scene.room_of(self.support)
        shut = self._closed(state, dfa.goal_support)  # a closed container to put into
        if where is None:
            estimate = (self.walk(state.agent, self.support) + 1 + toggles.get(support_room, 0)
                        + shut)  # fmt: skip
            # held: to cross a locked door it is put down, and later taken again and put
            return max(estimate, self._keys_first(state, here, support_room, 4))
        onward = self._onward(where)
        object_room = dfa.scene.room_of(where)
        doors = max(toggles.get(object_room, 0), toggles.get(support_room, 0))
        shut += self._shut(state, dfa.task.object)  # and the one it is taken from
        estimate = self.walk(state.agent, where) + 1 + onward + 1 + doors + shut
        # a locked door to cross: past it, the key is put down (one hand), the object taken
        # and put; the object cannot be in hand at the toggle, the key is
        return max(estimate, self._keys_first(state, here, object_room, 3),
                   self._keys_first(state, object_room, support_room, 3))  # fmt: skip

    def _keys_first(self, state: DFAState, start, end, after: int) -> int:
        """For each locked door every way from room ``start`` to room ``end`` crosses: the
        walk to face its key (unless held), the pickup, the walk on to face the door, the
        toggle, and the ``after`` manipulations the task still needs past it; the largest of
        these (0 when no door applies): each is a part of any way to the goal."""
        dfa = self.dfa
        largest = 0
        if start is None or end is None:  # in a doorway: no room to tell the side of
            return 0
        for door, key, sides in self.locks:
            if state.status[dfa.switch_index[door.name]] != "locked":
                continue
            if sides.get(start) == sides.get(end):
                continue
            door_field = self.field(door.cell)
            where = self._where(state, key)
            if where is None:  # the key in hand
                walk = door_field.get(state.agent, 0)
            else:
                walk = self.walk(state.agent, where) + 1 + _least_next_to(door_field, where)
                walk += self._shut(state, key)
            largest = max(largest, walk + 1 + after)
        return largest

    def _onward(self, where) -> int:
        """The walk from where the object is taken to facing the support: the fewest from a
        cell next to it (the agent faces the object, on the floor or in its holder, from
        one of them)."""
        known = self.onwards.get(where)
        if known is None:
            known = self.onwards[where] = _least_next_to(self.field(self.support), where)
        return known

    def _toggles(self, state: DFAState, start) -> dict:
        """Room -> the fewest doors not open on a way from ``start`` (each needs a toggle, a
        manipulation apart from the moves, the take and the put counted beside it)."""
        if start is None:
            return {}
        dfa = self.dfa

        def edges(room):
            for door in dfa.scene.doors:
                if room in door.rooms:
                    other = door.rooms[1] if door.rooms[0] == room else door.rooms[0]
                    yield other, int(state.status[dfa.switch_index[door.name]] != "open")

        return cheapest(start, edges)


def _least_next_to(field: dict, cell) -> int:
    """The least value of a distance field over the cells next to ``cell`` (0: none)."""
    x, y = cell
    return min((field[c] for dx, dy in STEPS.values() if (c := (x + dx, y + dy)) in field),
               default=0)  # fmt: skip


def _successors(dfa, subtasks, n, node):
    state, done = node
    for action in ACTIONS:
        after = dfa.step(state, action)
        if after == state:
            continue
        progress = done
        if not subtasks and action == HomeActions.toggle and _closes(state, after):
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


def _shortest_length(dfa, start, subtasks, budget: int, bound: _Bound):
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

    A* with :class:`_Bound` finds the optimum length L; then a breadth-first search that
    drops every node whose depth plus bound passes L returns the solution the plain
    breadth-first search returns (the first in the order of the actions): every node of a
    shortest path, and of the first shortest path to any such node, has depth plus bound at
    most L, so the pruning removes none of them. When L is not found within the budget, the
    plain search runs, for its reason."""
    bound = _Bound(dfa, subtasks)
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
