"""What the product planner keeps and how far it is from acceptance, per automaton state.

Holds:
    ProductRules -- for a grounded game and a task's automaton: the actions kept in a product
        state (by its automaton state and the holders' stacks), and an admissible bound on the
        commands still needed. Why both are sound: :mod:`taskdecomp.planner.temporal`.
    fact_letters -- the game's facts -> the automaton's letters (the labelling function).
    stutter_invariant -- whether reading a letter twice leads where reading it once does.

Per automaton state q: the *irrelevant* atoms, whose truth changes no transition from any
state reachable from q (the trace's rest may ignore them); the *required* atoms, without
which no path of the automaton from q reaches acceptance (some later state of every accepted
trace has them).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

from taskdecomp.ltl.automaton import TaskAutomaton
from taskdecomp.ltl.formula import Atom
from taskdecomp.planner.grounded import GroundedAction, GroundedGame

__all__ = ["ProductRules", "fact_letters", "stutter_invariant"]


def _atom_facts(atom: Atom, zones: dict[str, list[str]]) -> list[tuple[str, ...]]:
    """The game facts (predicate, scene names...) any of which makes ``atom`` true;
    ``zones``: room -> the text game's places in it (itself, or its zones)."""
    p, args = atom.predicate, atom.args
    if p in ("on", "in"):
        return [(p, *args)]
    if p == "open":
        return [("open", args[0])]
    if p == "closed":
        return [("closed", args[0]), ("locked", args[0])]
    if p == "holding":
        return [("in", args[0], "I")]
    return [("at", "P", zone) for zone in zones.get(args[0], [args[0]])]  # at


def _zones(grounded: GroundedGame) -> dict[str, list[str]]:
    """Room -> the names of its places in the text game (the room, or its zones)."""
    out: dict[str, list[str]] = {}
    for zone in grounded.text_game.scene.zones:
        out.setdefault(zone.room, []).append(zone.name)
    return out


def _fact_bits(grounded: GroundedGame) -> dict[tuple[str, ...], int]:
    """(predicate, scene names...) -> the fact's bit."""
    name = grounded.text_game.name_of
    return {
        (fact.name, *(name(a.name) for a in fact.arguments)): i
        for i, fact in enumerate(grounded.facts)
    }


def fact_letters(grounded: GroundedGame, atoms: tuple[Atom, ...]) -> list[int]:
    """Per atom, the bit mask of the game facts that make it true (0: never true)."""
    bit_of, zones = _fact_bits(grounded), _zones(grounded)
    return [sum(1 << bit_of[f] for f in _atom_facts(atom, zones) if f in bit_of) for atom in atoms]


def stutter_invariant(automaton: TaskAutomaton) -> bool:
    """Whether ``step(step(q, a), a) == step(q, a)`` for every state q and letter a: then a
    trace and the trace with a letter repeated (or a repeat removed) end in the same state.
    The minimal DFA of a formula without X has this (every state is reachable)."""
    delta = automaton.delta
    return all(delta[r][a] == r for row in delta for a, r in enumerate(row))


def _reachable(q: int, successors) -> set[int]:
    """The states reachable from ``q`` (q included); ``successors(r)``: r's next states."""
    found, frontier = {q}, [q]
    while frontier:
        for r in successors(frontier.pop()):
            if r not in found:
                found.add(r)
                frontier.append(r)
    return found


def _irrelevant(automaton: TaskAutomaton) -> list[int]:
    """Per state q, the atoms (a bit mask) whose value changes no transition of any state
    reachable from q."""
    n, delta = len(automaton.atoms), automaton.delta
    flips = []
    for row in delta:
        mask = 0
        for i in range(n):
            if all(row[a] == row[a ^ 1 << i] for a in range(len(row))):
                mask |= 1 << i
        flips.append(mask)
    nexts = [set(row) for row in delta]
    out = []
    for q in range(len(delta)):
        mask = (1 << n) - 1
        for r in _reachable(q, nexts.__getitem__):
            mask &= flips[r]
        out.append(mask)
    return out


def _required(automaton: TaskAutomaton) -> list[int]:
    """Per state q, the atoms (a bit mask) without which no path from q accepts: every
    accepted rest of a trace from q has a state where the atom holds."""
    n, delta, accepting = len(automaton.atoms), automaton.delta, automaton.accepting
    # per atom, per state: the next states by the letters without the atom
    without = [[{row[a] for a in range(len(row)) if not a >> i & 1} for row in delta]
               for i in range(n)]  # fmt: skip
    out = []
    for q in range(len(delta)):
        mask = 0
        if q not in accepting and q != automaton.dead:
            for i in range(n):
                if not _reachable(q, without[i].__getitem__) & accepting:
                    mask |= 1 << i
        out.append(mask)
    return out


@dataclass(frozen=True)
class _Named:
    """What the atoms that still matter name."""

    things: frozenset[str]  # on/in/holding(thing, ...)
    places: frozenset[tuple[str, str]]  # on/in(thing, holder)
    states: frozenset[str]  # open/closed(x)
    containers: frozenset[str]  # in(_, c), open(c), closed(c)


class ProductRules:
    """The actions kept and the bound, per product state (see the module docstring)."""

    def __init__(self, grounded: GroundedGame, automaton: TaskAutomaton) -> None:
        self.grounded = grounded
        self.automaton = automaton
        self.prunes = stutter_invariant(automaton)
        self.irrelevant = _irrelevant(automaton)
        self.required = _required(automaton)
        atoms = automaton.atoms
        facts, name = grounded.facts, grounded.text_game.name_of
        self._args = [tuple(name(a.name) for a in f.arguments) for f in facts]
        types = [tuple(a.type for a in f.arguments) for f in facts]
        self.room_bits = [i for i, f in enumerate(facts) if f.name == "at" and types[i][0] == "P"]
        self.keys = frozenset(self._args[i][0] for i, f in enumerate(facts) if f.name == "match")
        self.holders = sorted(grounded.stacks.index, key=grounded.stacks.index.__getitem__)
        self._kind = [self._classify(a, types) for a in grounded.actions]
        # (thing, place): the game has a drop of the thing there (none where a thing set
        # down would block the way: taskdecomp.scene.zones.zones_without_drop)
        dropped = {kind[1:] for kind in self._kind if kind is not None and kind[0] == "drop"}
        place = {self._args[i][0]: self._args[i][1] for i, f in enumerate(facts)
                 if f.name == "at" and types[i][0] in ("c", "s")}  # fmt: skip
        #: the puts a drop in the same place can stand in for
        self._droppable = {
            kind[1:] for kind in self._kind
            if kind is not None and kind[0] == "put" and (kind[1], place[kind[2]]) in dropped
        }  # fmt: skip
        #: the containers every insert into which a drop can stand in for
        puts = [k for k in self._kind if k is not None and k[0] == "put"]
        self._drop_instead = {
            c for c in place if all(k[1:] in self._droppable for k in puts if k[2] == c)
        }
        bit_of = _fact_bits(grounded)
        self._goal_views: dict[int, GroundedGame | None] = {}
        self.views = [self._view(self._goal_of(atoms, q, bit_of)) for q in range(automaton.states)]
        self._named_cache: dict[int, _Named] = {}
        self._kept: dict[tuple[int, tuple], dict[int, list[GroundedAction]]] = {}

    # -- the bound --------------------------------------------------------------------------

    def _goal_of(self, atoms: tuple[Atom, ...], q: int, bit_of) -> int:
        """The goal mask of q's required atoms for the quest heuristic: each required
        placement (one per thing: the heuristic carries each thing once) and one required
        room (when the text game has it whole, not cut into zones)."""
        goal, things, room = 0, set(), False
        zones = _zones(self.grounded)
        for i, atom in enumerate(atoms):
            if not self.required[q] >> i & 1:
                continue
            fact = (atom.predicate, *atom.args)
            if atom.predicate in ("on", "in") and atom.args[0] not in things and fact in bit_of:
                things.add(atom.args[0])
                goal |= 1 << bit_of[fact]
            elif (
                atom.predicate == "at"
                and not room
                and zones.get(atom.args[0], [atom.args[0]]) == [atom.args[0]]
                and ("at", "P", atom.args[0]) in bit_of
            ):
                room = True
                goal |= 1 << bit_of["at", "P", atom.args[0]]
        return goal

    def _view(self, goal: int) -> GroundedGame | None:
        """The grounded game with ``goal`` as its quest's, for its heuristic (shared)."""
        if not goal:
            return None
        if goal not in self._goal_views:
            view = copy.copy(self.grounded)
            view.goal = goal
            view._prepare_heuristic()
            self._goal_views[goal] = view
        return self._goal_views[goal]

    def bound(self, state: int, q: int) -> int:
        """At most the fewest commands from (state, q) to acceptance (q not dead)."""
        estimate = self.automaton.distance[q] or 0
        view = self.views[q]
        return estimate if view is None else max(estimate, view.heuristic(state))

    # -- the pruning ------------------------------------------------------------------------

    def _classify(self, action: GroundedAction, types) -> tuple[str, ...] | None:
        """('take', thing), ('put', thing, holder), ('open', container), ('close', x),
        ('drop', thing, place), or None (go, unlock, open a door)."""
        facts, args = self.grounded.facts, self._args
        added = [i for i in range(len(facts)) if action.add >> i & 1]
        deleted = {facts[i].name for i in range(len(facts)) if action.delete >> i & 1}
        for i in added:
            f = facts[i].name
            if f == "in" and args[i][1] == "I":
                return ("take", args[i][0])
            if f == "at" and types[i][0] not in ("P", "c", "s"):
                return ("drop", args[i][0], args[i][1])
            if f in ("on", "in") and types[i][1] in ("s", "c"):
                return ("put", args[i][0], args[i][1])
            if f == "open" and types[i][0] == "c":
                return ("open", args[i][0])
            if f == "closed" and "open" in deleted:
                return ("close", args[i][0])
        return None

    def _named(self, relevant: int) -> _Named:
        if relevant not in self._named_cache:
            atoms = [a for i, a in enumerate(self.automaton.atoms) if relevant >> i & 1]
            placed = [a for a in atoms if a.predicate in ("on", "in", "holding")]
            opens = [a.args[0] for a in atoms if a.predicate in ("open", "closed")]
            self._named_cache[relevant] = _Named(
                frozenset(a.args[0] for a in placed),
                frozenset((a.args[0], a.args[1]) for a in placed if a.predicate != "holding"),
                frozenset(opens),
                frozenset(opens) | {a.args[1] for a in atoms if a.predicate == "in"},
            )
        return self._named_cache[relevant]

    def kept(self, q: int, stacks: tuple) -> dict[int, list[GroundedAction]]:
        """The actions kept in automaton state ``q`` with the holders' ``stacks``, by the fact
        of the room they need (-1: none), in the order of their commands."""
        key = (q, stacks)
        if key in self._kept:
            return self._kept[key]
        if not self.prunes:
            self._kept[key] = self.grounded.by_room
            return self._kept[key]
        everything = (1 << len(self.automaton.atoms)) - 1
        named = self._named(everything & ~self.irrelevant[q])
        relevant = set(named.things | self.keys)
        holding_relevant = set()
        for holder, items in zip(self.holders, stacks, strict=True):
            low = next((k for k, item in enumerate(items) if item in relevant), None)
            if low is not None:  # what lies on a thing that matters may have to be moved
                relevant.update(items[low:])
                holding_relevant.add(holder)
        droppable = self._droppable
        by_room: dict[int, list[GroundedAction]] = {}
        for action, kind in zip(self.grounded.actions, self._kind, strict=True):
            if kind is None or not (
                (kind[0] == "take" and kind[1] not in relevant)
                or (kind[0] == "put" and kind[1:] not in named.places and kind[1:] in droppable)
                or (
                    kind[0] == "open"
                    and kind[1] not in named.containers | holding_relevant
                    and kind[1] in self._drop_instead
                )
                or (kind[0] == "close" and kind[1] not in named.states)
            ):
                by_room.setdefault(action.room, []).append(action)
        self._kept[key] = by_room
        return by_room

    def successors(self, state: int, q: int, stacks: tuple) -> list[GroundedAction]:
        """The kept actions applicable in ``state``."""
        by_room = self.kept(q, stacks)
        room = next((bit for bit in self.room_bits if state >> bit & 1), -1)
        found = [a for a in by_room.get(room, ()) if state & a.pre == a.pre] if room >= 0 else []
        if -1 in by_room:
            found += [a for a in by_room[-1] if state & a.pre == a.pre]
            found.sort(key=lambda a: a.command)
        return found
