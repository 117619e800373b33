"""The TextWorld game with its rules grounded once, and A* on it: the optimal planner.

Holds:
    GroundedGame -- every action of the game's knowledge base that can ever apply (found by
        delete-relaxed reachability on TextWorld's own matcher), each as bit masks of the
        facts it needs, removes and adds, with its Inform7 command; states are ints.
    optimal_plan -- A* from the start to the quest's goal with an admissible heuristic: the
        shortest plan, or why there is none, as a SearchResult.

Why it is exact. The grounding keeps every instance of every rule whose preconditions all
hold in the relaxed state (every fact reachable when nothing is ever deleted), which
contains each state the game can reach, so no applicable action is missed; an action is
then applied as TextWorld applies it (the preconditions not marked ``$`` removed, the
postconditions added). The search leaves out 'close' (see :mod:`taskdecomp.planner.search`
for why no shortest plan uses one) and the verbs the planner never takes.

The heuristic is admissible: :mod:`taskdecomp.planner.heuristic` says why.

The pruning keeps a shortest plan: it leaves out the takes of things no shortest plan
moves (a distractor is taken only when it lies in a stack above a goal's thing or a key, and
then off that stack, or off a holder where nothing can be set down), the opens of containers
no shortest plan needs open, and the puts on holders no goal names where a drop does as
well; :mod:`taskdecomp.planner.prune` lists them and proves that a shortest plan of the full
game (with the stacks) uses none of them.
"""

from __future__ import annotations

import heapq
import itertools
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

from taskdecomp.planner.heuristic import QuestBound
from taskdecomp.planner.prune import useless_actions
from taskdecomp.planner.search import DEFAULT_BUDGET, SearchResult
from taskdecomp.planner.stacks import Stacks
from taskdecomp.scene.zones import zones_without_drop

if TYPE_CHECKING:
    from taskdecomp.abstraction.game import TextGame
    from taskdecomp.planner.homes import KeptGame

__all__ = ["SKIPPED_VERBS", "GroundedAction", "GroundedGame", "optimal_plan"]


@dataclass(frozen=True)
class GroundedAction:
    command: str
    pre: int
    delete: int
    add: int
    room: int  # the fact id of at(P, r) it needs, -1 if none


class GroundedGame(QuestBound):
    """A TextGame's reachable actions as bit masks over its facts.

    ``text_game`` is the TextWorld game, or a home kept in the cache with the quest's goal
    (:class:`~taskdecomp.planner.homes.KeptGame`: the same facts, actions, start and goal,
    TextWorld not loaded)."""

    def __init__(
        self,
        text_game: TextGame | KeptGame,
        skipped: set[str] | frozenset[str] | None = None,
        prune: bool = True,
    ) -> None:
        """``skipped``: the verbs not grounded (SKIPPED_VERBS unless told; a task with time
        grounds 'close'); ``prune``: leave out the actions no shortest plan of the quest
        uses (sound for the quest only)."""
        self.text_game = text_game
        leave_out = SKIPPED_VERBS if skipped is None else skipped
        self.skipped, self.prune = leave_out, prune
        self.facts, reachable, start, events = game_parts(text_game, leave_out)
        #: the facts of the start state
        self.start_facts = start
        self.index = {fact: i for i, fact in enumerate(self.facts)}
        self.actions: list[GroundedAction] = []
        # nothing is dropped where it would block the way (a corridor one cell wide)
        cramped = zones_without_drop(text_game.scene)
        for command, pre_ids, post_ids in reachable:
            pre, post = set(pre_ids), set(post_ids)
            rooms = [i for i in pre_ids if self._player_at(self.facts[i])]
            if (
                command.startswith("drop ")
                and rooms
                and text_game.name_of(self.facts[rooms[0]].arguments[1].name) in cramped
            ):
                continue
            self.actions.append(
                GroundedAction(
                    command,
                    self._bits(pre),
                    self._bits(pre - post),
                    self._bits(post - pre),
                    rooms[0] if rooms else -1,
                )
            )
        self.start = self.mask(start)
        goal = [f for f in events[0] if all(f in other for other in events[1:])]
        # a goal fact no action can ever make true: a bit no state has, so the search
        # explores what it can reach and says why the goal is not there
        self.goal = sum(1 << self.index.get(f, len(self.facts)) for f in set(goal))
        # the goal room cut into zones (scene.zones): the player in any of them
        self.goal_any = sum(1 << self.index[f] for e in events for f in e
                            if f not in goal and f in self.index)  # fmt: skip
        self._prepare_heuristic()
        self.stacks = Stacks(text_game.scene, sorted({a.command for a in self.actions}))
        self.pruned = useless_actions(self) if prune else set()
        self.by_room: dict[int, list[GroundedAction]] = {}
        for grounded in self.actions:
            if grounded not in self.pruned:
                self.by_room.setdefault(grounded.room, []).append(grounded)

    def reached(self, state: int) -> bool:
        """Whether ``state`` wins: every goal fact, and the player in a zone of the goal
        room."""
        return state & self.goal == self.goal and (not self.goal_any or bool(state & self.goal_any))

    @staticmethod
    def _player_at(fact) -> bool:
        return fact.name == "at" and fact.arguments[0].name == "P"

    @staticmethod
    def _bits(ids) -> int:
        value = 0
        for i in ids:
            value |= 1 << i
        return value

    def mask(self, facts) -> int:
        value = 0
        for fact in facts:
            value |= 1 << self.index[fact]
        return value

    def successors(self, state: int) -> list[GroundedAction]:
        """The actions applicable in ``state``, in the order of their commands."""
        room = self.player_room(state)
        candidates = self.by_room.get(self._room_fact[room], []) if room is not None else []
        found = [a for a in candidates if state & a.pre == a.pre]
        found += [a for a in self.by_room.get(-1, []) if state & a.pre == a.pre]
        return sorted(found, key=lambda a: a.command) if self.by_room.get(-1) else found

    @staticmethod
    def apply(state: int, action: GroundedAction) -> int:
        return (state & ~action.delete) | action.add

    def named(self, state: int) -> list[str]:
        return [str(self.facts[i]) for i in range(len(self.facts)) if state >> i & 1]


#: the verbs whose rules are never grounded (see the module docstring): 'close', 'eat', and
#: the verbs no planner takes (planner.model.EXCLUDED_VERBS)
SKIPPED_VERBS = {"close", "lock", "look", "inventory", "examine", "eat"}


def game_parts(text_game, leave_out) -> tuple[list, list, list, list]:
    """The grounding's facts and actions (:func:`taskdecomp.planner.grounding.ground`), the
    start's facts and each winning event's facts (``[[]]`` without a quest) of a TextGame,
    or of a KeptGame, which has them without TextWorld."""
    kept = getattr(text_game, "parts", None)
    if kept is not None:
        return kept(leave_out)
    from taskdecomp.planner.grounding import ground

    game = text_game.game
    facts, reachable = ground(text_game, leave_out)
    events = [e.condition.preconditions for e in game.quests[0].win_events] if game.quests else [[]]
    return facts, reachable, list(game.world.state.facts), events


def optimal_plan(grounded: GroundedGame, budget: int = DEFAULT_BUDGET) -> SearchResult:
    """A shortest plan by A* (see the module's docstring), or why there is none."""
    started = time.perf_counter()
    stacks = grounded.stacks
    root = (grounded.start, stacks.start)  # the game state and the holders' stacks
    goal = grounded.goal
    best = {root: 0}
    parent: dict[tuple, tuple[tuple, str] | None] = {root: None}
    counter = itertools.count()
    # ties of f broken toward the deeper node (the larger g), then first come: the same
    # shortest length, far fewer states on the plateaus of a unit-cost search
    frontier = [(grounded.heuristic(grounded.start), 0, next(counter), 0, root)]
    while frontier:
        _, _, _, cost, node = heapq.heappop(frontier)
        if cost > best[node]:
            continue
        state, order = node
        if state & goal == goal and grounded.reached(state):
            plan = []
            while (step := parent[node]) is not None:
                node, command = step
                plan.append(command)
            return SearchResult(tuple(reversed(plan)), len(best), time.perf_counter() - started)
        if len(best) > budget:
            return SearchResult(
                None, len(best), time.perf_counter() - started,
                f"the search stopped after {budget:,} states without reaching the goal",
                exhausted_budget=True,
            )  # fmt: skip
        for action in grounded.successors(state):
            if not stacks.allows(order, action.command):
                continue  # MiniGrid takes from a holder's top only
            after = grounded.apply(state, action)
            child = (after, stacks.after(order, action.command))
            if cost + 1 < best.get(child, 1 << 60):
                best[child] = cost + 1
                parent[child] = (node, action.command)
                f = cost + 1 + grounded.heuristic(after)
                heapq.heappush(frontier, (f, -(cost + 1), next(counter), cost + 1, child))
    full = grounded.text_game.full()
    if full is not grounded.text_game:  # a kept home: why there is no plan, from TextWorld's
        return optimal_plan(GroundedGame(full, grounded.skipped, grounded.prune), budget)
    from taskdecomp.planner.model import TextWorldModel
    from taskdecomp.planner.search import _why_unreachable

    reached = {frozenset(grounded.facts[i] for i in range(len(grounded.facts)) if s >> i & 1)
               for s, _ in best}  # fmt: skip
    reason = _why_unreachable(TextWorldModel(grounded.text_game), dict.fromkeys(reached))
    return SearchResult(None, len(best), time.perf_counter() - started, reason)
