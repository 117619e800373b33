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

The heuristic is admissible: each unmet goal fact ``in/on(o, h)`` needs its own put or
insert; each object of an unmet goal that is not in hand needs its own take; the player
must still reach every room where such an object or holder stands and the goal room, so it
needs at least as many 'go' commands as the door-graph distance to the farthest of them
(when the doors join the rooms as a tree: as a walk that passes every door on the ways to
all of them, twice those doors less the longest way), and as the carrying legs (one hand:
each goal object is carried from its room to its holder's on its own, after a walk to the
first); and the door commands on the cheapest way to the farthest of them (on a tree: on the
ways to all of them): an 'open' per closed door; an 'unlock', an 'open' and, unless in hand,
the key's 'take' per locked one, unless the task moves that key itself. These are disjoint
kinds of command, so the sum never overestimates the remaining plan, and A* (which reopens a
state reached more cheaply) returns a shortest plan.

The pruning keeps a shortest plan: it leaves out the takes of things no shortest plan
moves (a distractor is taken only when it lies in a stack above a goal's thing or a key,
and then only off that stack), the opens of containers no shortest plan needs open, and the
puts on holders no goal names (a drop does as well); :mod:`taskdecomp.planner.prune` lists
them and proves that a shortest plan of the full game (with the stacks) uses none of them.
"""

from __future__ import annotations

import heapq
import itertools
import time
from dataclasses import dataclass
from typing import Any

from textworld.generator.inform7 import Inform7Game
from textworld.logic import Proposition, State

from taskdecomp.abstraction.game import TextGame
from taskdecomp.planner.model import EXCLUDED_VERBS
from taskdecomp.planner.prune import useless_actions
from taskdecomp.planner.search import DEFAULT_BUDGET, SearchResult
from taskdecomp.planner.stacks import Stacks
from taskdecomp.scene.geometry import cheapest
from taskdecomp.scene.zones import zones_without_drop

__all__ = ["SKIPPED_VERBS", "GroundedAction", "GroundedGame", "optimal_plan"]


@dataclass(frozen=True)
class GroundedAction:
    command: str
    pre: int
    delete: int
    add: int
    room: int  # the fact id of at(P, r) it needs, -1 if none


class GroundedGame:
    """A TextGame's reachable actions as bit masks over its facts."""

    def __init__(
        self,
        text_game: TextGame,
        skipped: set[str] | frozenset[str] | None = None,
        prune: bool = True,
    ) -> None:
        """``skipped``: the verbs not grounded (SKIPPED_VERBS unless told; a task with time
        grounds 'close'); ``prune``: leave out the actions no shortest plan of the quest
        uses (sound for the quest only)."""
        game = text_game.game
        self.text_game = text_game
        leave_out = SKIPPED_VERBS if skipped is None else skipped
        rules = [r for r in game.kb.rules.values() if r.name.split("/")[0] not in leave_out]
        constants = game.kb.types.constants_mapping
        start = list(game.world.state.facts)
        relaxed = State(game.kb.logic, start)
        actions: dict[str, Any] = {}
        while True:
            new = [
                a for a in relaxed.all_applicable_actions(rules, constants) if str(a) not in actions
            ]
            if not new:
                break
            for action in new:
                actions[str(action)] = action
                relaxed.add_facts(action.postconditions)
        self.facts: list[Proposition] = []
        self.index: dict[Proposition, int] = {}
        for fact in sorted(relaxed.facts, key=str):
            self.index[fact] = len(self.facts)
            self.facts.append(fact)
        ordered = sorted(actions.values(), key=str)
        commands = Inform7Game(game).gen_commands_from_actions(ordered)
        self.actions: list[GroundedAction] = []
        # nothing is dropped where it would block the way (a corridor one cell wide)
        cramped = zones_without_drop(text_game.scene)
        # one command text can name several actions ('go east' from each room): keep them all
        for command, action in sorted(zip(commands, ordered, strict=True), key=lambda p: p[0]):
            pre, post = set(action.preconditions), set(action.postconditions)
            rooms = [f for f in pre if f.name == "at" and f.arguments[0].name == "P"]
            if (
                command.startswith("drop ")
                and rooms
                and text_game.name_of(rooms[0].arguments[1].name) in cramped
            ):
                continue
            self.actions.append(
                GroundedAction(
                    command,
                    self.mask(pre),
                    self.mask(pre - post),
                    self.mask(post - pre),
                    self.index[rooms[0]] if rooms else -1,
                )
            )
        self.start = self.mask(start)
        events = (
            [e.condition.preconditions for e in game.quests[0].win_events] if game.quests else [[]]
        )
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

    # -- the heuristic ----------------------------------------------------------------------

    def _prepare_heuristic(self) -> None:
        facts = self.facts
        name = lambda v: v.name  # noqa: E731
        self._room_fact: dict[str, int] = {}
        links: dict[str, set[str]] = {}
        static_room: dict[str, str] = {}
        self._doors: list[tuple[str, str, str]] = []  # (room, door, room) both ways
        status: dict[tuple[str, str], int] = {}  # (open|closed|locked, door) -> fact bit
        keys: dict[str, str] = {}  # door -> its key
        in_hand: dict[str, int] = {}  # object -> the bit of in(object, I)
        for i, f in enumerate(facts):
            args = [name(a) for a in f.arguments]
            if f.name == "in" and args[1:] == ["I"]:
                in_hand[args[0]] = i
            elif f.name == "at" and args[0] == "P":
                self._room_fact[args[1]] = i
            elif f.name == "link":
                links.setdefault(args[0], set()).add(args[2])
                self._doors.append((args[0], args[1], args[2]))
            elif f.name == "at" and args[0][0] in "cs":
                static_room[args[0]] = args[1]
            elif f.name in ("open", "closed", "locked") and args[0][0] == "d":
                status[f.name, args[0]] = i
            elif f.name == "match":
                keys[args[1]] = args[0]
        self._status = status
        self._keys = set(keys.values())
        # what the door costs read of a state: the doors' status and the keys in hand
        self._door_mask = sum(1 << bit for bit in status.values())
        self._door_mask |= sum(1 << in_hand[k] for k in keys.values() if k in in_hand)
        self._door_cache: dict[tuple[str, int], dict[str, int]] = {}
        self._key_held = {door: in_hand.get(key, -1) for door, key in keys.items()}
        self._rooms = sorted(self._room_fact)
        self._distance = {room: _distances(room, links) for room in self._rooms}
        self._tree_paths, self._tree_doors = _tree_paths(self._rooms, self._doors)
        goal_facts = [facts[i] for i in range(len(facts)) if self.goal >> i & 1]
        self._goal_room = next((name(f.arguments[1]) for f in goal_facts if f.name == "at"), None)
        self._goals = []  # (goal fact bit, object, holder's room, held bit, {fact bit: room})
        for f in goal_facts:
            if f.name not in ("in", "on"):
                continue
            obj, holder = name(f.arguments[0]), name(f.arguments[1])
            held = in_hand.get(obj, -1)
            places = {}
            for i, g in enumerate(facts):
                args = [name(a) for a in g.arguments]
                if args[:1] == [obj] and g.name in ("at", "in", "on") and args[1] != "I":
                    places[i] = args[1] if g.name == "at" else static_room.get(args[1])
            self._goals.append((self.index[f], obj, static_room.get(holder), held, places))
        # a key the task itself moves: its take is counted with the goal objects' already
        goal_objects = {g[1] for g in self._goals}
        self._goal_key_doors = {door for door, key in keys.items() if key in goal_objects}

    def player_room(self, state: int) -> str | None:
        for room in self._rooms:
            if state >> self._room_fact[room] & 1:
                return room
        return None

    def heuristic(self, state: int) -> int:
        room = self.player_room(state)
        if room is None:
            return 0
        must_visit = {self._goal_room} if self._goal_room else set()
        distance = self._distance[room]
        puts = takes = legs = 0
        approach: int | None = None  # the walk to the first goal object not in hand
        holding_one = False
        for bit, _obj, holder_room, held, places in self._goals:
            if state >> bit & 1:
                continue
            puts += 1
            must_visit.add(holder_room)
            if held >= 0 and state >> held & 1:
                holding_one = True
                legs += distance.get(holder_room, 0) if holder_room else 0
                continue
            takes += 1
            where = next((r for i, r in places.items() if state >> i & 1), None)
            must_visit.add(where)
            if where is not None and holder_room is not None:
                legs += self._distance[where].get(holder_room, 0)
                near = distance.get(where, 0)
                approach = near if approach is None else min(approach, near)
        rooms = [r for r in must_visit if r]
        # one hand: each goal object is carried on its own from its room to its holder's
        carried = legs + (0 if holding_one or approach is None else approach)
        if self._tree_paths is not None:
            walk, doors = self._tree_bounds(state, room, rooms)
            return puts + takes + max(walk, carried) + doors
        walk = max((distance.get(r, 0) for r in rooms), default=0)
        door_key = (room, state & self._door_mask)
        costs = self._door_cache.get(door_key)
        if costs is None:
            costs = self._door_cache[door_key] = self._door_costs(state, room)
        doors = max((costs.get(r, 0) for r in rooms), default=0)
        return puts + takes + max(walk, carried) + doors

    def _tree_bounds(self, state: int, room: str, rooms: list[str]) -> tuple[int, int]:
        """When the doors join the rooms as a tree: every door on the paths from ``room`` to
        the ``rooms`` must be passed, so the walk is at least twice their number less the
        longest of the paths (a walk that need not come back), and each such door that is
        shut costs its door commands (:meth:`_door_step`) once."""
        paths = self._tree_paths[room]
        used = 0
        for target in rooms:
            used |= paths[target]
        edges = used.bit_count()
        walk = 2 * edges - max((paths[t].bit_count() for t in rooms), default=0)
        doors = 0
        while used:
            low = used & -used
            doors += self._door_step(state, self._tree_doors[low.bit_length() - 1])
            used ^= low
        return walk, doors

    def _door_step(self, state: int, door: str) -> int:
        """The door commands a pass through ``door`` needs now: none if open, an 'open' if
        closed; 'unlock', 'open' and, unless its key is in hand (or moved by the task), the
        key's 'take' if locked."""
        status = self._status
        if ("locked", door) in status and state >> status["locked", door] & 1:
            held = self._key_held.get(door, -1)
            in_hand = held >= 0 and state >> held & 1
            return 2 + (0 if in_hand or door in self._goal_key_doors else 1)
        if ("open", door) in status and state >> status["open", door] & 1:
            return 0
        return 1

    def _door_costs(self, state: int, start: str) -> dict[str, int]:
        """Room -> the fewest door commands on a way there from ``start``: an 'open' per
        closed door, and for a locked one its 'unlock', its 'open' and, unless its key is in
        hand, the key's 'take' (Dijkstra; not a 'go', nor a put or take of a goal object)."""

        def edges(room: str):
            for here, door, there in self._doors:
                if here == room:
                    yield there, self._door_step(state, door)

        return cheapest(start, edges)

    def named(self, state: int) -> list[str]:
        return [str(self.facts[i]) for i in range(len(self.facts)) if state >> i & 1]


#: the verbs whose rules are never grounded (see the module docstring)
SKIPPED_VERBS = {"close", "lock", "look", "inventory", "examine", "eat"} | set(EXCLUDED_VERBS)


def _tree_paths(rooms: list[str], doors: list[tuple[str, str, str]]):
    """When the doors join the rooms as a tree (one way between any two): room -> room ->
    the doors of the way between them as a bit mask over ``doors_by_bit``; (None, None)
    otherwise."""
    names = sorted({door for _, door, _ in doors})
    if len(names) != len(rooms) - 1:
        return None, None
    bit = {door: i for i, door in enumerate(names)}
    paths: dict[str, dict[str, int]] = {}
    for start in rooms:
        found = {start: 0}
        frontier = [start]
        while frontier:
            here = frontier.pop()
            for a, door, b in doors:
                if a == here and b not in found:
                    found[b] = found[here] | 1 << bit[door]
                    frontier.append(b)
        if len(found) != len(rooms):
            return None, None
        paths[start] = found
    return paths, names


def _distances(start: str, links: dict[str, set[str]]) -> dict[str, int]:
    """Room -> the fewest 'go' commands from ``start``."""
    return cheapest(start, lambda room: ((other, 1) for other in sorted(links.get(room, ()))))


def optimal_plan(grounded: GroundedGame, budget: int = DEFAULT_BUDGET) -> SearchResult:
    """A shortest plan by A* (see the module's docstring), or why there is none."""
    started = time.perf_counter()
    stacks = grounded.stacks
    root = (grounded.start, stacks.start)  # the game state and the holders' stacks
    goal = grounded.goal
    best = {root: 0}
    parent: dict[tuple, tuple[tuple, str] | None] = {root: None}
    counter = itertools.count()
    frontier = [(grounded.heuristic(grounded.start), next(counter), 0, root)]
    while frontier:
        _, _, cost, node = heapq.heappop(frontier)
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
                heapq.heappush(
                    frontier, (cost + 1 + grounded.heuristic(after), next(counter), cost + 1, child)
                )
    from taskdecomp.planner.model import TextWorldModel
    from taskdecomp.planner.search import _why_unreachable

    reached = {frozenset(grounded.facts[i] for i in range(len(grounded.facts)) if s >> i & 1)
               for s, _ in best}  # fmt: skip
    reason = _why_unreachable(TextWorldModel(grounded.text_game), dict.fromkeys(reached))
    return SearchResult(None, len(best), time.perf_counter() - started, reason)
